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

/// Contact angle by the θ/2 method, METHOD eq. (46) with l the contact *diameter* (A23):
/// `θ = 2 atan(2h / l)`, following the protocol of METHOD §10.1:
/// h = highest liquid centre − top wall-layer centre; l = 2a, a = mean over 36 azimuth bins
/// of the outermost first-layer liquid particle's distance from the drop's vertical centroid
/// axis, + l0/2. Returns degrees, `None` without liquid. Assumes a horizontal plate (+z up).
pub fn contact_angle_half_deg(
    liquid: &[crate::particles::Vec3],
    wall_top_z: f64,
    l0: f64,
) -> Option<f64> {
    if liquid.is_empty() {
        return None;
    }
    let n = liquid.len() as f64;
    let (cx, cy) = (
        liquid.iter().map(|p| p.x).sum::<f64>() / n,
        liquid.iter().map(|p| p.y).sum::<f64>() / n,
    );
    let z_min = liquid.iter().map(|p| p.z).fold(f64::MAX, f64::min);
    let z_max = liquid.iter().map(|p| p.z).fold(f64::MIN, f64::max);
    const BINS: usize = 36;
    let mut outer = [f64::NAN; BINS];
    for p in liquid.iter().filter(|p| p.z < z_min + 0.5 * l0) {
        let (dx, dy) = (p.x - cx, p.y - cy);
        let az = dy.atan2(dx) + std::f64::consts::PI;
        let b = ((az / (2.0 * std::f64::consts::PI) * BINS as f64) as usize).min(BINS - 1);
        let r = dx.hypot(dy);
        if outer[b].is_nan() || r > outer[b] {
            outer[b] = r;
        }
    }
    let filled: Vec<f64> = outer.iter().copied().filter(|r| !r.is_nan()).collect();
    if filled.is_empty() {
        return None;
    }
    let a = filled.iter().sum::<f64>() / filled.len() as f64 + 0.5 * l0;
    let h = z_max - wall_top_z;
    Some((2.0 * (h / a).atan()).to_degrees())
}
