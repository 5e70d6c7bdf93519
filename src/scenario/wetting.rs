//! `[wetting]`: which surface-tension / wettability model acts on the liquid, the solid it
//! wets, and the detection parameters of METHOD §7.1–§7.2 (defaults from METHOD §9.2).

use super::Scenario;
use crate::kernel::Radii;
use crate::models::SurfaceForce;
use crate::models::kitazaki_hata1972::{self as kh, SurfaceEnergy};
use crate::models::surface_tension::adhesion::AdhesionForce;
use crate::models::surface_tension::classify::Classifier;
use crate::models::surface_tension::kondo2007::{KondoForce, PotentialConstants};
use crate::models::surface_tension::natsume2022;
use crate::models::surface_tension::virtual_work::Reading;
use serde::{Deserialize, Serialize};

/// Known model names.
pub const MODELS: &[&str] = &["none", "adhesion", "kondo", "natsume"];

/// `wetting.eq37_direction`: the direction of eq. (37)'s force on the wetting targets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Eq37Direction {
    /// Along F_i of eq. (36): the second line of eq. (37) read literally (the default).
    Force,
    /// Along n^in with the normal part F_i · n^in: the first line.
    Normal,
}

/// `[wetting]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WettingSpec {
    /// `adhesion` (Kondo's potential with coefficients from the works of cohesion
    /// and adhesion, per solid particle), `kondo` (prescribed angle, docs/method.md §5.2),
    /// `natsume` (the paper's model, §7) or `none`.
    pub model: String,
    /// The solid the liquid wets: a `[materials.NAME]` with `surface_energy`, or a library
    /// solid (`nureru materials`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solid: Option<String>,
    /// Instead of `solid`: the purely dispersive synthetic solid of METHOD §12.6 whose Young
    /// angle with the liquid is this [degrees].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub young_angle_deg: Option<f64>,
    /// `kondo` only: prescribed contact angle [degrees] of eq. (6); default: the solid's
    /// Young angle.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_angle_deg: Option<f64>,
    /// Potential radius r_e^st [l0] (3.1); at most the largest neighbour radius.
    pub re_st: f64,
    /// η of eq. (23) (0.2).
    pub eta: f64,
    /// β1 of the eigenvalue test (0.2).
    pub beta1: f64,
    /// β2 of the eigenvalue test (0.8).
    pub beta2: f64,
    /// Marrone scan radius h [l0] (1.05).
    pub marrone_h: f64,
    /// Wall-neighbour radius r_wn [l0] (3.1, METHOD A11).
    pub r_wn: f64,
    /// Inner particles within r_pin [l0] of a solid move with the wall (V-pred, METHOD
    /// A12); 0 switches pinning off.
    pub r_pin: f64,
    /// Width Dx of the Heaviside of eq. (38) (0.75, I8).
    pub heaviside_width: f64,
    /// Multiply every C^k by the calibration factor k_cal of METHOD §12.4 so that a free
    /// drop shows the physical Laplace pressure (false: the paper's literal scale).
    pub calibrate: bool,
    /// With `calibrate`: the relaxed-drop factor of METHOD §12.4 on top of the lattice-sphere
    /// k_cal (the part of the surface force the MPS projection does not turn into pressure;
    /// measured by `nureru calibrate`, default [`natsume2022::RELAXED_FACTOR`]; 1 = the
    /// static lattice-sphere calibration only).
    pub calibration_relaxed: f64,
    /// Direction of eq. (37)'s force on the wetting targets: `force` (along F_i of eq. 36,
    /// the second line of eq. 37 read literally, the default) or `normal` (along n^in with
    /// the normal part F_i · n^in, the first line: `d (P^n − P^n|flat) / h n^in`, P^n the
    /// force in the normal direction). Outer particles are the same either way (F^l is
    /// along n^in). `natsume` only.
    pub eq37_direction: Eq37Direction,
}

impl WettingSpec {
    /// Whether eq. (37) acts on the targets along n^in (`eq37_direction = "normal"`).
    pub fn eq37_along_normal(&self) -> bool {
        self.eq37_direction == Eq37Direction::Normal
    }

    /// The classifier of this table for spacing `l0` (lengths from l0 units to metres), with
    /// α0 computed on the lattice.
    pub fn classifier(&self, l0: f64) -> Classifier {
        Classifier {
            l0,
            re_st: self.re_st * l0,
            alpha0: PotentialConstants::compute(l0, self.re_st * l0).alpha0,
            eta: self.eta,
            beta1: self.beta1,
            beta2: self.beta2,
            marrone_h: self.marrone_h * l0,
            r_wn: self.r_wn * l0,
            r_pin: self.r_pin * l0,
        }
    }

    /// What the static virtual-work test reads of this table (lengths in l0).
    pub fn cap_reading(&self) -> Reading {
        Reading {
            classifier: self.classifier(1.0),
            heaviside_width: self.heaviside_width,
            along_normal: self.eq37_along_normal(),
        }
    }
}

/// The surface-force models a scenario's `[wetting]` selects (none, `adhesion`, `kondo` or
/// `natsume`); `shape_of_id[id]` is the `[[geometry]]` entry of each solid particle (by
/// persistent id; anything for liquid ids). Errors name the scenario key.
pub fn surface_models(
    sc: &super::Scenario,
    radii: &Radii,
    shape_of_id: &[usize],
) -> Result<Vec<Box<dyn SurfaceForce>>, (String, String)> {
    let Some(res) = sc.resolve_wetting()? else {
        return Ok(Vec::new());
    };
    let (w, l0) = (&sc.wetting, radii.l0);
    Ok(match w.model.as_str() {
        "adhesion" => {
            let by_shape = (0..sc.geometry.len())
                .map(|gi| sc.work_of_adhesion(gi))
                .collect::<Check<Vec<f64>>>()?;
            let w_a: Vec<f64> = shape_of_id
                .iter()
                .map(|&gi| by_shape.get(gi).copied().unwrap_or(f64::NAN))
                .collect();
            vec![Box::new(AdhesionForce::new(
                res.gamma_l,
                &w_a,
                l0,
                w.re_st * l0,
            ))]
        }
        "kondo" => vec![Box::new(KondoForce::new(
            res.gamma_l,
            res.kondo_angle_deg.unwrap_or(90.0),
            l0,
            w.re_st * l0,
        ))],
        "natsume" => {
            let energies = natsume2022::Energies {
                gamma_l: res.gamma_l,
                gamma_s: res.gamma_s,
                gamma_sl: res.gamma_sl,
            };
            vec![Box::new(
                natsume2022::NatsumeForce::new(
                    w.classifier(l0),
                    energies,
                    w.calibrate.then_some(w.calibration_relaxed),
                    w.heaviside_width,
                )
                .along_normal(w.eq37_along_normal()),
            )]
        }
        _ => Vec::new(),
    })
}

impl Default for WettingSpec {
    fn default() -> Self {
        Self {
            model: "none".into(),
            solid: None,
            young_angle_deg: None,
            contact_angle_deg: None,
            re_st: 3.1,
            eta: 0.2,
            beta1: 0.2,
            beta2: 0.8,
            marrone_h: 1.05,
            r_wn: 3.1,
            r_pin: 3.1,
            heaviside_width: 0.75,
            calibrate: true,
            calibration_relaxed: crate::models::surface_tension::natsume2022::RELAXED_FACTOR,
            eq37_direction: Eq37Direction::Force,
        }
    }
}

/// The surface energies a wetting run uses, resolved from the scenario [N/m].
#[derive(Debug, Clone, Copy)]
pub struct ResolvedWetting {
    /// γ_l (the liquid's `surface_tension`).
    pub gamma_l: f64,
    /// γ_s of the solid (NaN when only `kondo.contact_angle_deg` is known).
    pub gamma_s: f64,
    /// γ_sl from eq. (40) (NaN as above).
    pub gamma_sl: f64,
    /// Young angle of eq. (5) [degrees]; None for complete / non-wetting or unknown solids.
    pub young_angle_deg: Option<f64>,
    /// Angle the `kondo` model prescribes [degrees].
    pub kondo_angle_deg: Option<f64>,
}

type Check<T> = Result<T, (String, String)>;

/// `wetting.KEY` must be one of `known`: the error names what it is and the known values.
/// Components [N/m] → library units [mJ/m²].
fn energy_of(c: [f64; 3]) -> SurfaceEnergy {
    SurfaceEnergy::new(c[0] * 1e3, c[1] * 1e3, c[2] * 1e3)
}

impl Scenario {
    /// Surface energy components of a material: the scenario's `surface_energy`, else the
    /// library's (in mJ/m²).
    fn surface_energy(&self, name: &str) -> Option<SurfaceEnergy> {
        match self.materials.get(name).and_then(|m| m.surface_energy) {
            Some(c) => Some(energy_of(c)),
            None => kh::find(name).map(|m| m.energy),
        }
    }

    /// The work of adhesion W_a = γ_l + γ_s − γ_sl [N/m] (eq. 28, γ_s − γ_sl from eq. 40) of
    /// the liquid on the solid of `[[geometry]]` entry `gi`: its `material`, else the
    /// `[wetting]` solid; NaN for a fluid shape.
    pub fn work_of_adhesion(&self, gi: usize) -> Check<f64> {
        let g = &self.geometry[gi];
        let is_solid = matches!(
            g,
            super::Geometry::Plate { .. } | super::Geometry::Tank { .. }
        );
        if !is_solid {
            return Ok(f64::NAN);
        }
        let gamma_l = self.liquid().surface_tension;
        let Some(name) = g.material() else {
            let res = self.resolve_wetting()?;
            return match res {
                Some(r) if r.gamma_s.is_finite() => Ok(gamma_l + r.gamma_s - r.gamma_sl),
                _ => Err((
                    "wetting.solid".into(),
                    format!(
                        "geometry[{gi}] has no `material` and [wetting] names no solid: set \
                         `solid` or `young_angle_deg`, or the shape's `material`"
                    ),
                )),
            };
        };
        let solid = self.named_solid(name, &format!("geometry[{gi}].material"))?;
        let (gamma_s, gamma_sl) = self.solid_energies(&solid)?;
        Ok(gamma_l + gamma_s - gamma_sl)
    }

    /// The solid `name` (a `[materials.*]` with `surface_energy` or a library solid); the
    /// error names `key`.
    fn named_solid(&self, name: &str, key: &str) -> Check<SurfaceEnergy> {
        self.surface_energy(name).ok_or_else(|| {
            (
                key.to_string(),
                format!(
                    "unknown solid `{name}`: define [materials.{name}] with surface_energy = \
                     [dispersion, dipole, hydrogen] in N/m, or use a library solid (nureru materials)"
                ),
            )
        })
    }

    /// γ_s and γ_sl [N/m] of `solid` against the liquid (eq. 40 with the liquid's
    /// Kitazaki–Hata components; γ_l itself is the liquid's `surface_tension`).
    fn solid_energies(&self, solid: &SurfaceEnergy) -> Check<(f64, f64)> {
        let liquid =
            self.liquid_energy("γ_sl (eq. 40) needs the liquid's Kitazaki–Hata components")?;
        Ok((solid.total() * 1e-3, kh::gamma_sl(solid, &liquid) * 1e-3))
    }

    /// The liquid's Kitazaki–Hata components; the error (`why`) names its key.
    fn liquid_energy(&self, why: &str) -> Check<SurfaceEnergy> {
        let key = || format!("materials.{}.surface_energy", self.fluid.material);
        self.surface_energy(&self.fluid.material)
            .ok_or_else(|| (key(), why.into()))
    }

    /// Resolve the wetting energies (None for `model = "none"`); errors name the key.
    pub fn resolve_wetting(&self) -> Check<Option<ResolvedWetting>> {
        let w = &self.wetting;
        if w.model == "none" {
            return Ok(None);
        }
        let gamma_l = self.liquid().surface_tension;
        let solid = match (&w.solid, w.young_angle_deg) {
            (Some(_), Some(_)) => {
                return Err((
                    "wetting.young_angle_deg".into(),
                    "give either `solid` or `young_angle_deg`, not both".into(),
                ));
            }
            (Some(name), None) => Some(self.named_solid(name, "wetting.solid")?),
            (None, Some(theta)) => {
                if !(theta > 0.0 && theta < 180.0) {
                    return Err((
                        "wetting.young_angle_deg".into(),
                        format!("must be in (0, 180) degrees, got {theta}"),
                    ));
                }
                let liquid =
                    self.liquid_energy("the synthetic solid needs the liquid's components")?;
                if liquid.dispersion <= 0.0 {
                    let key = format!("materials.{}.surface_energy", self.fluid.material);
                    return Err((key, "needs a dispersion component > 0".into()));
                }
                Some(kh::synthetic_dispersive_solid(theta, &liquid))
            }
            (None, None) => None,
        };
        let (gamma_s, gamma_sl, young) = match solid {
            Some(s) => {
                let (gs, gsl) = self.solid_energies(&s)?;
                let theta = kh::Wetting::from_cos((gs - gsl) / gamma_l).theta_deg();
                (gs, gsl, theta)
            }
            None => (f64::NAN, f64::NAN, None),
        };
        let kondo = w.contact_angle_deg.or(young);
        match w.model.as_str() {
            "natsume" if solid.is_none() => Err((
                "wetting.solid".into(),
                "the natsume model needs the solid: set `solid` or `young_angle_deg`".into(),
            )),
            "kondo" if kondo.is_none() => Err((
                "wetting.contact_angle_deg".into(),
                "the kondo model needs a contact angle: set `contact_angle_deg`, or a \
                 partially wetting `solid` / `young_angle_deg`"
                    .into(),
            )),
            _ => Ok(Some(ResolvedWetting {
                gamma_l,
                gamma_s,
                gamma_sl,
                young_angle_deg: young,
                kondo_angle_deg: kondo,
            })),
        }
    }
}

/// Keys of `[wetting]` the `kondo` model reads; every other one is `natsume`'s, except
/// `contact_angle_deg`, which only `kondo` reads.
const KONDO_KEYS: &[&str] = &[
    "model",
    "solid",
    "young_angle_deg",
    "contact_angle_deg",
    "re_st",
];

/// Which model reads `key`, for the error message.
fn uses(key: &str) -> &'static str {
    match key {
        "contact_angle_deg" => {
            "only `kondo` prescribes an angle; the other models' comes from the solid"
        }
        _ => "a `natsume` key",
    }
}

/// Whether the model named `model` reads the `[wetting]` key `key` (undotted); `none` and
/// unknown names read everything (nothing to refuse).
pub fn model_reads(model: &str, key: &str) -> bool {
    match model {
        "kondo" => KONDO_KEYS.contains(&key),
        "adhesion" => KONDO_KEYS.contains(&key) && key != "contact_angle_deg",
        "natsume" => key != "contact_angle_deg",
        _ => true,
    }
}

/// The first key of `w` set to something other than its default that `w.model` does not
/// read: a setting that would be silently ignored. A key written at its default (as in the
/// `scenario.toml` a run writes) is accepted, and so is anything under an explicit
/// `model = "none"`, which switches the whole table off (see [`missing_model`]).
fn ignored_key(w: &WettingSpec) -> Option<String> {
    let reads = |key: &str| model_reads(&w.model, key);
    let set = toml::Table::try_from(w).ok()?;
    let default = toml::Table::try_from(WettingSpec::default()).ok()?;
    set.iter()
        .find(|(k, v)| !reads(k) && default.get(k.as_str()) != Some(v))
        .map(|(k, _)| k.clone())
}

/// A `[wetting]` table with keys but no `model` in the scenario's `text`: its first key
/// (dotted), which would have no effect, since the default model is `none`.
pub fn missing_model(text: &str) -> Option<String> {
    let raw: toml::Table = toml::from_str(text).ok()?;
    let w = raw.get("wetting")?.as_table()?;
    if w.contains_key("model") {
        return None;
    }
    // The key written first, so that the error points at the top of the table (the toml
    // crate orders a table's keys alphabetically).
    w.keys()
        .map(|k| format!("wetting.{k}"))
        .min_by_key(|k| super::error::line_of_key(text, k))
}

/// Value checks of `[wetting]` (the radii against `r_max` [l0], the largest list radius).
pub fn validate(sc: &Scenario, r_max: f64) -> Check<()> {
    let w = &sc.wetting;
    if !MODELS.contains(&w.model.as_str()) {
        return Err((
            "wetting.model".into(),
            format!("unknown model `{}`; known: {}", w.model, MODELS.join(", ")),
        ));
    }
    if let Some(key) = ignored_key(w) {
        return Err((
            format!("wetting.{key}"),
            format!("is not used by the `{}` model ({})", w.model, uses(&key)),
        ));
    }
    for (gi, g) in sc.geometry.iter().enumerate() {
        if w.model == "adhesion" {
            sc.work_of_adhesion(gi)?;
        } else if g.material().is_some() {
            return Err((
                format!("geometry[{gi}].material"),
                format!(
                    "only the `adhesion` wetting model wets each solid by its own material \
                     (model is `{}`)",
                    w.model
                ),
            ));
        }
    }
    if w.model == "none" {
        return Ok(());
    }
    if let Some(t) = w.contact_angle_deg
        && !(t > 0.0 && t < 180.0)
    {
        return Err((
            "wetting.contact_angle_deg".into(),
            format!("must be in (0, 180) degrees, got {t}"),
        ));
    }
    let c = w.calibration_relaxed;
    if !(c.is_finite() && (0.2..=5.0).contains(&c)) {
        return Err((
            "wetting.calibration_relaxed".into(),
            format!("must be a factor in [0.2, 5] (1 = lattice-sphere calibration only), got {c}"),
        ));
    }
    for (key, v) in [("re_st", w.re_st), ("r_wn", w.r_wn)] {
        if !(v > 1.0 && v <= r_max) {
            return Err((
                format!("wetting.{key}"),
                format!("must be in (1, largest radius {r_max}] l0, got {v}"),
            ));
        }
    }
    if !(w.r_pin >= 0.0 && w.r_pin <= r_max) {
        return Err((
            "wetting.r_pin".into(),
            format!(
                "must be in [0, {r_max}] l0 (0 = no pinning), got {}",
                w.r_pin
            ),
        ));
    }
    for (key, v) in [("eta", w.eta), ("beta1", w.beta1), ("beta2", w.beta2)] {
        if !(v > 0.0 && v < 1.0) {
            return Err((
                format!("wetting.{key}"),
                format!("must be in (0, 1), got {v}"),
            ));
        }
    }
    if w.beta1 >= w.beta2 {
        return Err((
            "wetting.beta2".into(),
            format!("must exceed beta1 = {}, got {}", w.beta1, w.beta2),
        ));
    }
    for (key, v) in [
        ("marrone_h", w.marrone_h),
        ("heaviside_width", w.heaviside_width),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err((format!("wetting.{key}"), format!("must be > 0, got {v}")));
        }
    }
    let gamma_l = sc.liquid().surface_tension;
    if !(gamma_l.is_finite() && gamma_l > 0.0) {
        return Err((
            format!("materials.{}.surface_tension", sc.fluid.material),
            "the wetting model needs the liquid's surface tension > 0 [N/m]".into(),
        ));
    }
    sc.resolve_wetting().map(|_| ())
}
