//! Surface-tension models (docs/method.md §5, §7): `adhesion` (Kondo's potential
//! with coefficients from the works of cohesion and adhesion), the inter-particle potential of
//! Kondo et al. (2007) and its lattice constants, the surface-tension free-surface detection and wetting
//! classification, the Ishii–Sugii (2012) force, the proposed `natsume` wetting model, and a static
//! virtual-work test of which contact angle a model's forces hold a drop at.
//!
//! [`WettingModel`] is the one register of the models a scenario's `[wetting] model = "…"`
//! selects: each variant carries its model's own typed parameters (declared, defaulted and
//! checked in the model's module), so a key the chosen model does not read is a parse error,
//! and a model's name is written only here.

pub mod adhesion;
pub mod classify;
pub mod ishii_sugii2012;
pub mod kondo2007;
pub mod natsume2022;
pub mod virtual_work;

use crate::models::SurfaceForce;
use serde::{Deserialize, Serialize};

/// The wetting model of a run and its parameters: `[wetting] model = "NAME"` plus the keys
/// of that model (lengths in l0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "model", rename_all = "lowercase")]
pub enum WettingModel {
    /// No surface tension. Every other key of the table is accepted and ignored, so that
    /// `--set wetting.model="none"` switches any table off.
    #[default]
    None,
    /// Surface-energy pair potential ([`adhesion`]).
    Adhesion(adhesion::AdhesionParams),
    /// Kondo's potential with a prescribed angle ([`kondo2007`]).
    Kondo(kondo2007::KondoParams),
    /// The paper's model ([`natsume2022`]).
    Natsume(natsume2022::NatsumeParams),
}

/// What the scenario resolves for a model to be built (SI units).
#[derive(Debug, Clone)]
pub struct WettingInputs {
    /// Particle spacing l0 [m].
    pub l0: f64,
    /// γ_l of the liquid [N/m].
    pub gamma_l: f64,
    /// γ_s of the `[wetting]` solid [N/m] (NaN when unknown).
    pub gamma_s: f64,
    /// γ_sl of eq. (40) [N/m] (NaN when unknown).
    pub gamma_sl: f64,
    /// Young angle of the `[wetting]` solid [degrees], when it wets partially.
    pub young_deg: Option<f64>,
    /// Work of adhesion of every particle's material by persistent id [N/m] (NaN for the
    /// liquid); only `adhesion` reads it.
    pub w_a_by_id: Vec<f64>,
}

impl WettingModel {
    /// The names `model` takes, in the order `nureru` lists them.
    pub const NAMES: &'static [&'static str] = &["none", "adhesion", "kondo", "natsume"];

    /// The model's name in a scenario.
    pub fn name(&self) -> &'static str {
        match self {
            WettingModel::None => "none",
            WettingModel::Adhesion(_) => "adhesion",
            WettingModel::Kondo(_) => "kondo",
            WettingModel::Natsume(_) => "natsume",
        }
    }

    /// The model called `name` with its default parameters; None for an unknown name.
    pub fn named(name: &str) -> Option<Self> {
        let table: toml::Table = [("model".to_string(), toml::Value::from(name))]
            .into_iter()
            .collect();
        table.try_into().ok()
    }

    /// The models that read the `[wetting]` key `key`: those whose parameters do not refuse
    /// it as an unknown field (a probe of the parameter structs, not a kept list).
    pub fn readers_of(key: &str) -> Vec<&'static str> {
        Self::NAMES
            .iter()
            .filter(|name| {
                let probe: toml::Table = [
                    ("model".to_string(), toml::Value::from(**name)),
                    (key.to_string(), toml::Value::from(0)),
                ]
                .into_iter()
                .collect();
                **name != "none"
                    && probe
                        .try_into::<Self>()
                        .err()
                        .is_none_or(|e| !e.message().starts_with("unknown field"))
            })
            .copied()
            .collect()
    }

    /// The `[pressure]` keys (TOML lines) of the core the model's sweep cases run on; empty
    /// for the default core. `adhesion` runs on the consistent core, where its drops rest
    /// (docs/resting-drop.md); on the default core they boil and are pulled toward 90°
    /// (docs/wetting.md). Its built-in scenarios set the same keys.
    pub fn pressure_table(&self) -> &'static str {
        match self {
            WettingModel::Adhesion(_) => {
                "gradient_form = \"consistent\"\nclip_negative = false\ntolerance = 1e-3\n"
            }
            _ => "",
        }
    }

    /// Potential radius r_e^st [l0] of the models that have one.
    pub fn re_st(&self) -> Option<f64> {
        match self {
            WettingModel::None => None,
            WettingModel::Adhesion(p) => Some(p.re_st),
            WettingModel::Kondo(p) => Some(p.re_st),
            WettingModel::Natsume(p) => Some(p.re_st),
        }
    }

    /// What the static virtual-work test reads (lengths in l0): `natsume`'s parameters, or
    /// its defaults with this model's potential radius.
    pub fn cap_reading(&self) -> virtual_work::Reading {
        match self {
            WettingModel::Natsume(p) => p.cap_reading(),
            other => natsume2022::NatsumeParams {
                re_st: other.re_st().unwrap_or(3.1),
                ..Default::default()
            }
            .cap_reading(),
        }
    }

    /// Value checks of the model's own keys against `r_max` [l0], the largest list radius;
    /// the error names the key (undotted).
    pub fn check(&self, r_max: f64) -> Result<(), (String, String)> {
        match self {
            WettingModel::None => Ok(()),
            WettingModel::Adhesion(p) => p.check(r_max),
            WettingModel::Kondo(p) => p.check(r_max),
            WettingModel::Natsume(p) => p.check(r_max),
        }
    }

    /// The surface force of the model (None for `none`).
    pub fn build(&self, inputs: &WettingInputs) -> Option<Box<dyn SurfaceForce>> {
        match self {
            WettingModel::None => None,
            WettingModel::Adhesion(p) => Some(Box::new(p.build(inputs))),
            WettingModel::Kondo(p) => Some(Box::new(p.build(inputs))),
            WettingModel::Natsume(p) => Some(Box::new(p.build(inputs))),
        }
    }
}

/// A potential or list radius `v` [l0] must lie in (1, r_max]; the error names `key`.
pub(crate) fn check_radius(key: &str, v: f64, r_max: f64) -> Result<(), (String, String)> {
    if v > 1.0 && v <= r_max {
        Ok(())
    } else {
        Err((
            key.to_string(),
            format!("must be in (1, largest radius {r_max}] l0, got {v}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_registered_name_selects_its_own_model() {
        for name in WettingModel::NAMES {
            let m = WettingModel::named(name).expect("a registered name parses");
            assert_eq!(m.name(), *name);
        }
        assert_eq!(WettingModel::named("potts"), None);
    }

    #[test]
    fn a_key_is_read_by_the_models_whose_parameters_declare_it() {
        assert_eq!(
            WettingModel::readers_of("re_st"),
            ["adhesion", "kondo", "natsume"]
        );
        assert_eq!(WettingModel::readers_of("contact_angle_deg"), ["kondo"]);
        assert_eq!(WettingModel::readers_of("heaviside_width"), ["natsume"]);
        assert!(WettingModel::readers_of("heaviside_widht").is_empty());
    }
}
