//! Scenarios and materials embedded in the binary, so `nureru run NAME` works anywhere.

use super::{Material, Scenario, ScenarioError};

/// Name of the scenario `nureru run` uses without an argument.
pub const DEFAULT: &str = "glass-coarse";

/// (name, TOML text) of every built-in scenario.
pub const SCENARIOS: &[(&str, &str)] = &[
    (
        "adhesion-glass-coarse",
        include_str!("../../scenarios/adhesion-glass-coarse.toml"),
    ),
    (
        "adhesion-nylon-coarse",
        include_str!("../../scenarios/adhesion-nylon-coarse.toml"),
    ),
    (
        "adhesion-paraffin-coarse",
        include_str!("../../scenarios/adhesion-paraffin-coarse.toml"),
    ),
    (
        "two-materials-coarse",
        include_str!("../../scenarios/two-materials-coarse.toml"),
    ),
    ("dam-break", include_str!("../../scenarios/dam-break.toml")),
    (
        "dam-break-3d",
        include_str!("../../scenarios/dam-break-3d.toml"),
    ),
    (
        "droplet-paper",
        include_str!("../../scenarios/droplet-paper.toml"),
    ),
    (
        "hydrostatic",
        include_str!("../../scenarios/hydrostatic.toml"),
    ),
    ("glass", include_str!("../../scenarios/glass.toml")),
    ("nylon", include_str!("../../scenarios/nylon.toml")),
    ("paraffin", include_str!("../../scenarios/paraffin.toml")),
    (
        "glass-coarse",
        include_str!("../../scenarios/glass-coarse.toml"),
    ),
    (
        "nylon-coarse",
        include_str!("../../scenarios/nylon-coarse.toml"),
    ),
    (
        "paraffin-coarse",
        include_str!("../../scenarios/paraffin-coarse.toml"),
    ),
];

/// TOML text of a built-in scenario.
pub fn text(name: &str) -> Option<&'static str> {
    SCENARIOS.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// Load a built-in scenario by name, or a TOML file by path, applying `--set` overrides.
pub fn load(name_or_path: &str, overrides: &[String]) -> Result<Scenario, ScenarioError> {
    let path = std::path::Path::new(name_or_path);
    if path.is_file() {
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Read {
            path: name_or_path.to_string(),
            source: e,
        })?;
        return Scenario::from_toml_with_overrides(&text, name_or_path, overrides);
    }
    if let Ok(meta) = std::fs::metadata(path)
        && text(name_or_path).is_none()
    {
        let what = if meta.is_dir() {
            "a directory"
        } else {
            "not a regular file"
        };
        return Err(ScenarioError::NotAFile {
            path: name_or_path.to_string(),
            what,
        });
    }
    if name_or_path == "-" {
        return Err(ScenarioError::NotAFile {
            path: name_or_path.to_string(),
            what: "standard input, which is not read",
        });
    }
    match text(name_or_path) {
        Some(t) => {
            Scenario::from_toml_with_overrides(t, &format!("{name_or_path}.toml"), overrides)
        }
        None => Err(ScenarioError::NotFound(name_or_path.to_string())),
    }
}

/// Built-in materials: the liquids of the Kitazaki–Hata library (`nureru materials`), with
/// γ_l the sum of their components.
pub fn material(name: &str) -> Option<Material> {
    let m = crate::models::kitazaki_hata1972::find(name)?;
    m.density?;
    let e = m.energy;
    Some(Material {
        density: m.density,
        viscosity: m.viscosity,
        surface_tension: Some(e.total() * 1e-3),
        surface_energy: Some([e.dispersion * 1e-3, e.dipole * 1e-3, e.hydrogen * 1e-3]),
        source: Some(m.source.to_string()),
    })
}
