//! Measurements taken during a run (surge front, fluid extent).

use crate::step::Simulation;

/// Surge-front position: largest x of a liquid particle centre + l0/2 [m] (the particle's
/// own half-spacing, so that the initial column of width a reads a).
pub fn surge_front(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    (0..p.n_fluid())
        .map(|i| p.pos[i].x)
        .fold(f64::NEG_INFINITY, f64::max)
        + 0.5 * sim.radii.l0
}

/// Extent of the liquid along the gravity direction [m] (+ one spacing).
pub fn extent_along(pos: &[crate::particles::Vec3], dir: &crate::particles::Vec3) -> f64 {
    let (lo, hi) = pos.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
        let s = p.dot(dir);
        (lo.min(s), hi.max(s))
    });
    if pos.is_empty() { 0.0 } else { hi - lo }
}
