//! Scenarios and materials embedded in the binary, so `nureru run NAME` works anywhere.

use super::{Material, Scenario, ScenarioError};

/// Name of the scenario `nureru run` uses without an argument.
pub const DEFAULT: &str = "dam-break";

/// (name, TOML text) of every built-in scenario.
pub const SCENARIOS: &[(&str, &str)] = &[
    ("dam-break", include_str!("../../scenarios/dam-break.toml")),
    (
        "droplet-paper",
        include_str!("../../scenarios/droplet-paper.toml"),
    ),
    (
        "hydrostatic",
        include_str!("../../scenarios/hydrostatic.toml"),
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
    match text(name_or_path) {
        Some(t) => {
            Scenario::from_toml_with_overrides(t, &format!("{name_or_path}.toml"), overrides)
        }
        None => Err(ScenarioError::NotFound(name_or_path.to_string())),
    }
}

/// Built-in materials (liquids for now; METHOD §10.1 Table 2 water).
pub fn material(name: &str) -> Option<Material> {
    match name {
        "water" => Some(Material {
            density: Some(1000.0),
            viscosity: Some(1.0e-3),
            surface_tension: Some(0.0728),
            source: Some(
                "METHOD.md §10.1 and §9.2 (rho 1000 kg/m3, mu 1e-3 Pa s, gamma 72.8 mN/m)".into(),
            ),
        }),
        _ => None,
    }
}
