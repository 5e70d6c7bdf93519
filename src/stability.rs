//! Time-step limits checked before a run (METHOD §12.3, §9.1 step 8). They need only the
//! scenario's parameters (the fluid's height comes from the shapes' analytic extents,
//! [`crate::geometry::fluid_extent_along`]), so an unstable dt is refused before the
//! geometry is built.

use crate::scenario::Scenario;
use serde::Serialize;

/// One stability limit on dt.
#[derive(Debug, Clone, Serialize)]
pub struct Limit {
    /// `courant`, `viscous` (later `capillary`).
    pub name: &'static str,
    /// Largest stable dt [s].
    pub dt_max_s: f64,
    /// How it was obtained.
    pub formula: String,
}

/// dt exceeds a limit.
#[derive(Debug, thiserror::Error)]
#[error(
    "unstable time step: numerics.dt = {dt:e} s exceeds the {name} limit {limit:.3e} s ({formula}); lower numerics.dt or pass --allow-unstable-dt"
)]
pub struct UnstableDt {
    /// Limit name.
    pub name: &'static str,
    /// The scenario's dt.
    pub dt: f64,
    /// The limit.
    pub limit: f64,
    /// How the limit was computed.
    pub formula: String,
}

/// The limits for a scenario whose fluid spans `fluid_height` along gravity.
pub fn limits(sc: &Scenario, fluid_height: f64) -> Vec<Limit> {
    let n = &sc.numerics;
    let liquid = sc.liquid();
    let g = n.gravity.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut out = Vec::new();
    let (u, why) = match n.velocity_scale {
        Some(u) => (u, format!("numerics.velocity_scale = {u} m/s")),
        None => {
            let u = (2.0 * g * fluid_height).sqrt();
            (
                u,
                format!("U = sqrt(2 g H) = {u:.3} m/s, H = {fluid_height:.4} m"),
            )
        }
    };
    if u > 0.0 {
        out.push(Limit {
            name: "Courant",
            dt_max_s: n.courant_max * n.l0 / u,
            formula: format!("courant_max {} x l0 / U, {why}", n.courant_max),
        });
    }
    let nu = liquid.viscosity / liquid.density;
    if nu > 0.0 {
        out.push(Limit {
            name: "viscous",
            dt_max_s: 0.125 * n.l0 * n.l0 / nu,
            formula: format!("0.125 l0^2 / nu, nu = {nu:.3e} m^2/s"),
        });
    }
    if sc.wetting.model != "none" && liquid.surface_tension > 0.0 {
        let g = liquid.surface_tension;
        out.push(Limit {
            name: "capillary",
            dt_max_s: (liquid.density * n.l0.powi(3) / (2.0 * std::f64::consts::PI * g)).sqrt(),
            formula: format!("sqrt(rho l0^3 / (2 pi gamma)) (Brackbill), gamma = {g} N/m"),
        });
    }
    out
}

/// Refuse a dt above any limit unless `allow` (the explicit override).
pub fn check(sc: &Scenario, limits: &[Limit], allow: bool) -> Result<(), UnstableDt> {
    let dt = sc.numerics.dt;
    match limits.iter().find(|l| dt > l.dt_max_s) {
        Some(l) if !allow => Err(UnstableDt {
            name: l.name,
            dt,
            limit: l.dt_max_s,
            formula: l.formula.clone(),
        }),
        _ => Ok(()),
    }
}
