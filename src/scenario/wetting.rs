//! `[wetting]`: the solid the liquid wets and the wetting model with its own parameters
//! (the register [`WettingModel`]: one variant per model, its keys declared, defaulted and
//! checked in the model's module).

use super::Scenario;
use crate::kernel::Radii;
use crate::models::SurfaceForce;
use crate::models::kitazaki_hata1972::{self as kh, SurfaceEnergy};
use crate::models::surface_tension::WettingInputs;
pub use crate::models::surface_tension::WettingModel;
use serde::{Deserialize, Serialize};

/// `[wetting]`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct WettingSpec {
    /// The solid the liquid wets: a `[materials.NAME]` with `surface_energy`, or a library
    /// solid (`nureru materials`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solid: Option<String>,
    /// Instead of `solid`: the purely dispersive synthetic solid of docs/method.md §12 whose Young
    /// angle with the liquid is this [degrees].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub young_angle_deg: Option<f64>,
    /// `model = "NAME"` (one of [`WettingModel::NAMES`]) and that model's keys.
    #[serde(flatten)]
    pub model: WettingModel,
}

/// The surface-force models a scenario's `[wetting]` selects (none, or one);
/// `shape_of_id[id]` is the `[[geometry]]` entry of each solid particle (by persistent id;
/// anything for liquid ids). Errors name the scenario key.
pub fn surface_models(
    sc: &super::Scenario,
    radii: &Radii,
    shape_of_id: &[usize],
) -> Result<Vec<Box<dyn SurfaceForce>>, (String, String)> {
    let Some(res) = sc.resolve_wetting()? else {
        return Ok(Vec::new());
    };
    let w_a_by_id = if matches!(sc.wetting.model, WettingModel::Adhesion(_)) {
        let by_shape = (0..sc.geometry.len())
            .map(|gi| sc.work_of_adhesion(gi))
            .collect::<Check<Vec<f64>>>()?;
        shape_of_id
            .iter()
            .map(|&gi| by_shape.get(gi).copied().unwrap_or(f64::NAN))
            .collect()
    } else {
        Vec::new()
    };
    let inputs = WettingInputs {
        l0: radii.l0,
        gamma_l: res.gamma_l,
        gamma_s: res.gamma_s,
        gamma_sl: res.gamma_sl,
        young_deg: res.young_angle_deg,
        w_a_by_id,
    };
    Ok(sc.wetting.model.build(&inputs).into_iter().collect())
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
        if w.model == WettingModel::None {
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
        let kondo = match &w.model {
            WettingModel::Kondo(p) => p.angle_deg(young),
            _ => young,
        };
        match w.model {
            WettingModel::Natsume(_) if solid.is_none() => Err((
                "wetting.solid".into(),
                "the natsume model needs the solid: set `solid` or `young_angle_deg`".into(),
            )),
            WettingModel::Kondo(_) if kondo.is_none() => Err((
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
    let adhesion = matches!(w.model, WettingModel::Adhesion(_));
    for (gi, g) in sc.geometry.iter().enumerate() {
        if adhesion {
            sc.work_of_adhesion(gi)?;
        } else if g.material().is_some() {
            return Err((
                format!("geometry[{gi}].material"),
                format!(
                    "only the `adhesion` wetting model wets each solid by its own material \
                     (model is `{}`)",
                    w.model.name()
                ),
            ));
        }
    }
    if w.model == WettingModel::None {
        return Ok(());
    }
    w.model
        .check(r_max)
        .map_err(|(key, msg)| (format!("wetting.{key}"), msg))?;
    let gamma_l = sc.liquid().surface_tension;
    if !(gamma_l.is_finite() && gamma_l > 0.0) {
        return Err((
            format!("materials.{}.surface_tension", sc.fluid.material),
            "the wetting model needs the liquid's surface tension > 0 [N/m]".into(),
        ));
    }
    sc.resolve_wetting().map(|_| ())
}
