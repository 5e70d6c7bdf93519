//! Time-step limits checked before a run (docs/method.md §15). They need only the
//! scenario's parameters (the fluid's height comes from the shapes' analytic extents,
//! [`crate::geometry::fluid_extent_along`]), so an unstable dt is refused before the
//! geometry is built.

use crate::scenario::{Scenario, WettingModel};
use serde::Serialize;

/// One stability limit on dt.
#[derive(Debug, Clone, Serialize)]
pub struct Limit {
    /// `Courant`, `viscous`, `capillary` or `surface-force`.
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

/// Safety factor of the surface-force limit: the 0.25 of the SPH force condition
/// dt <= 0.25 sqrt(h / |a|) (Monaghan 1992; Morris, Fox & Zhu 1997), which keeps the
/// displacement a dt^2 the surface force makes in one step below l0 / 16.
pub const SURFACE_FORCE_SAFETY: f64 = 0.25;

/// The limits for a scenario whose fluid spans `fluid_height` along gravity.
pub fn limits(sc: &Scenario, fluid_height: f64) -> Vec<Limit> {
    let n = &sc.numerics;
    let liquid = sc.liquid();
    let g = n.gravity.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut out = Vec::new();
    let (mut u, mut why) = match n.velocity_scale {
        Some(u) => (u, format!("numerics.velocity_scale = {u} m/s")),
        None => {
            let u = (2.0 * g * fluid_height).sqrt();
            (
                u,
                format!("U = sqrt(2 g H) = {u:.3} m/s, H = {fluid_height:.4} m"),
            )
        }
    };
    // A moving boundary carries the liquid next to it at its own speed.
    let wall = |v: [f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    if let Some((i, w)) = (sc.geometry.iter().map(|g| wall(g.velocity())).enumerate())
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .filter(|(_, w)| *w > u)
    {
        (u, why) = (
            w,
            format!("U = {w} m/s, the speed of geometry[{i}].velocity"),
        );
    }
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
    if sc.wetting.model != WettingModel::None && liquid.surface_tension > 0.0 {
        let g = liquid.surface_tension;
        out.push(Limit {
            name: "capillary",
            dt_max_s: (liquid.density * n.l0.powi(3) / (2.0 * std::f64::consts::PI * g)).sqrt(),
            formula: format!("sqrt(rho l0^3 / (2 pi gamma)) (Brackbill), gamma = {g} N/m"),
        });
        // The explicit surface force's own limit (docs/known-problems.md, "The surface-force
        // time-step limit"): dt <= 0.25 sqrt(l0 / a_s), the force condition of Monaghan
        // (1992) and Morris et al. (1997) with their factor 0.25, for the surface force's
        // acceleration scale a_s = 2 pi gamma / (rho l0^2), Brackbill's capillary scale. The
        // largest surface acceleration measured on glass-coarse is 1.0 a_s; it is Morris
        // (2000) and Adami, Hu & Adams (2010)'s capillary condition 0.25 sqrt(rho h^3 / (2 pi
        // sigma)) with h = l0.
        let a_s = 2.0 * std::f64::consts::PI * g / (liquid.density * n.l0 * n.l0);
        out.push(Limit {
            name: "surface-force",
            dt_max_s: SURFACE_FORCE_SAFETY * (n.l0 / a_s).sqrt(),
            formula: format!(
                "{SURFACE_FORCE_SAFETY} sqrt(l0 / a_s), a_s = 2 pi gamma / (rho l0^2) = {a_s:.4e} \
                 m/s^2 the surface force's acceleration scale (Morris 2000), gamma = {g} N/m"
            ),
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
