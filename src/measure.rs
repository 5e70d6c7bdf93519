//! Measurements taken during a run: surge front, fluid extent, and the contact angle of a
//! drop on a plate by three methods (θ/2 eq. 46, spherical-cap fit, volume-consistent).

use crate::particles::Vec3;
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

/// Contact angle by the θ/2 method, eq. (46) with l the contact *diameter*:
/// `θ = 2 atan(2h / l)`, following the protocol of docs/method.md §13:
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
    let z_max = liquid.iter().map(|p| p.z).fold(f64::MIN, f64::max);
    let a = contact_radius(liquid, wall_top_z, l0)?;
    let h = z_max - wall_top_z;
    // Nothing above the plate (the liquid ran off its edge): no angle, not a negative one.
    (h > 0.0).then(|| (2.0 * (h / a).atan()).to_degrees())
}

/// The largest connected group of points (link distance `link`): the drop without its
/// splashed satellites, so that a lone particle does not set the drop height.
pub fn main_body(pos: &[Vec3], link: f64) -> Vec<usize> {
    use std::collections::HashMap;
    let key = |p: &Vec3| {
        (
            (p.x / link).floor() as i64,
            (p.y / link).floor() as i64,
            (p.z / link).floor() as i64,
        )
    };
    let mut cells: HashMap<(i64, i64, i64), Vec<usize>> = HashMap::new();
    for (i, p) in pos.iter().enumerate() {
        cells.entry(key(p)).or_default().push(i);
    }
    let mut label = vec![usize::MAX; pos.len()];
    let mut best: Vec<usize> = Vec::new();
    for start in 0..pos.len() {
        if label[start] != usize::MAX {
            continue;
        }
        let mut group = vec![start];
        label[start] = start;
        let mut k = 0;
        while k < group.len() {
            let i = group[k];
            k += 1;
            let (cx, cy, cz) = key(&pos[i]);
            for dz in -1..=1 {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        for &j in cells
                            .get(&(cx + dx, cy + dy, cz + dz))
                            .into_iter()
                            .flatten()
                        {
                            if label[j] == usize::MAX && (pos[j] - pos[i]).norm() <= link {
                                label[j] = start;
                                group.push(j);
                            }
                        }
                    }
                }
            }
        }
        if group.len() > best.len() {
            best = group;
        }
    }
    best.sort_unstable();
    best
}

/// Contact radius a [m] of the θ/2 protocol (docs/method.md §13): mean over 36 azimuth bins of
/// the outermost first-layer particle's distance from the vertical centroid axis, + l0/2.
///
/// The first layer is every particle below half a spacing above the layer's nominal height,
/// l0 above the top wall layer's centres (`wall_top_z`), or above the lowest particle if the
/// whole drop sits higher. Taking the lowest particle alone as the layer's height let one
/// particle nestled deep between the wall particles (0.3 l0 above them in a nylon run)
/// leave most of the real first layer out, shrink a and raise θ/2 and the volume angle.
pub fn contact_radius(liquid: &[Vec3], wall_top_z: f64, l0: f64) -> Option<f64> {
    if liquid.is_empty() {
        return None;
    }
    let n = liquid.len() as f64;
    let (cx, cy) = (
        liquid.iter().map(|p| p.x).sum::<f64>() / n,
        liquid.iter().map(|p| p.y).sum::<f64>() / n,
    );
    let z_min = liquid.iter().map(|p| p.z).fold(f64::MAX, f64::min);
    let layer = z_min.max(wall_top_z + l0);
    const BINS: usize = 36;
    let mut outer = [f64::NAN; BINS];
    for p in liquid.iter().filter(|p| p.z < layer + 0.5 * l0) {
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
    Some(filled.iter().sum::<f64>() / filled.len() as f64 + 0.5 * l0)
}

pub use crate::cap::cap_volume;

/// Volume-consistent contact angle [degrees]: the cap with the measured base radius `a` that
/// holds the liquid volume `v` (cap volume grows monotonically with θ; bisection).
pub fn contact_angle_volume_deg(v: f64, a: f64) -> Option<f64> {
    if !(v > 0.0 && a > 0.0) {
        return None;
    }
    let (mut lo, mut hi) = (1e-4, std::f64::consts::PI - 1e-4);
    if cap_volume(a, hi) < v {
        return Some(hi.to_degrees());
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if cap_volume(a, mid) < v {
            lo = mid
        } else {
            hi = mid
        }
    }
    Some((0.5 * (lo + hi)).to_degrees())
}

/// Least-squares sphere through `pts` (algebraic fit `|x|² + D·x + F = 0`): (centre, radius).
pub fn fit_sphere(pts: &[Vec3]) -> Option<(Vec3, f64)> {
    if pts.len() < 4 {
        return None;
    }
    let mut ata = nalgebra::Matrix4::<f64>::zeros();
    let mut atb = nalgebra::Vector4::<f64>::zeros();
    for p in pts {
        let row = nalgebra::Vector4::new(p.x, p.y, p.z, 1.0);
        ata += row * row.transpose();
        atb += row * (-p.norm_squared());
    }
    let s = ata.cholesky()?.solve(&atb);
    let c = Vec3::new(-0.5 * s[0], -0.5 * s[1], -0.5 * s[2]);
    let r2 = c.norm_squared() - s[3];
    (r2 > 0.0).then(|| (c, r2.sqrt()))
}

/// Contact angle from a sphere fitted to the drop's free-surface particles above the
/// contact-line region (z > plane + 1.5 l0), docs/method.md §13. The plane is the wall
/// surface, `wall_top_z + l0/2`; the particle centres lie l0/2 inside the liquid surface,
/// so l0/2 is added to the fitted radius. `cos θ = −(z_c − z_plane)/R`.
pub fn contact_angle_fit_deg(surface: &[Vec3], wall_top_z: f64, l0: f64) -> Option<f64> {
    let plane = wall_top_z + 0.5 * l0;
    let pts: Vec<Vec3> = surface
        .iter()
        .copied()
        .filter(|p| p.z > plane + 1.5 * l0)
        .collect();
    let (c, r) = fit_sphere(&pts)?;
    let cos = (-(c.z - plane) / (r + 0.5 * l0)).clamp(-1.0, 1.0);
    Some(cos.acos().to_degrees())
}

/// The three contact angles of a drop on a horizontal plate [degrees] (None where not
/// measurable), and the geometry they come from.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactAngles {
    /// θ/2 method, eq. (46) with l the contact diameter (docs/method.md §13).
    pub half: Option<f64>,
    /// Spherical-cap fit to the surface particles.
    pub fit: Option<f64>,
    /// Cap of the measured base radius holding the particle volume N l0³.
    pub volume: Option<f64>,
}

/// Measure a drop from its liquid positions, a surface flag per liquid particle, the top
/// wall-layer centre height and l0. Only the main body (link 1.5 l0) counts.
pub fn contact_angles(
    liquid: &[Vec3],
    surface: &[bool],
    wall_top_z: f64,
    l0: f64,
) -> ContactAngles {
    let body = main_body(liquid, 1.5 * l0);
    let pos: Vec<Vec3> = body.iter().map(|&i| liquid[i]).collect();
    // A drop whose lowest particle is more than one spacing above the first liquid layer
    // (which sits l0 above the wall's centres) has left the plate, and one whose highest is
    // not above the wall's centres has run off its edge: neither has a contact angle.
    let z_min = pos.iter().map(|p| p.z).fold(f64::INFINITY, f64::min);
    let z_max = pos.iter().map(|p| p.z).fold(f64::NEG_INFINITY, f64::max);
    if pos.is_empty() || z_min > wall_top_z + 2.0 * l0 || z_max <= wall_top_z {
        return ContactAngles::default();
    }
    let surf: Vec<Vec3> = body
        .iter()
        .filter(|&&i| surface.get(i).copied().unwrap_or(false))
        .map(|&i| liquid[i])
        .collect();
    let a = contact_radius(&pos, wall_top_z, l0);
    ContactAngles {
        half: contact_angle_half_deg(&pos, wall_top_z, l0),
        fit: contact_angle_fit_deg(&surf, wall_top_z, l0),
        volume: a.and_then(|a| contact_angle_volume_deg(pos.len() as f64 * l0.powi(3), a)),
    }
}

/// A tank's pressure against depth ([`hydrostatic_line`]).
#[derive(Debug, Clone, Copy)]
pub struct HydrostaticLine {
    /// dP/d(depth) of the least-squares line [Pa/m] (ρ g for a resting column).
    pub slope: f64,
    /// RMS deviation from the line in the mid-depth layer [Pa].
    pub mid_rms: f64,
    /// Particles in the mid-depth layer.
    pub mid_count: usize,
    /// Column depth, top centre − bottom centre + l0 [m].
    pub depth: f64,
}

/// Least-squares line P = a + b·depth through a liquid column's interior particles (heights
/// `z`, pressures `p`; below the surface layer), and the RMS deviation from it of the
/// particles in the mid-depth layer: how a tank reads against ρ g (tests/hydrostatic.rs,
/// `experiments/tank.rs`).
pub fn hydrostatic_line(z: &[f64], p: &[f64], l0: f64) -> HydrostaticLine {
    let z_top = z.iter().cloned().fold(f64::MIN, f64::max);
    let z_bot = z.iter().cloned().fold(f64::MAX, f64::min);
    let h = z_top - z_bot + l0;
    let pts: Vec<(f64, f64)> = z
        .iter()
        .zip(p)
        .filter(|(zi, _)| **zi < z_top - 1.5 * l0)
        .map(|(zi, pi)| (z_top - zi, *pi))
        .collect();
    let n = pts.len() as f64;
    let mx = pts.iter().map(|q| q.0).sum::<f64>() / n;
    let my = pts.iter().map(|q| q.1).sum::<f64>() / n;
    let sxy: f64 = pts.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|q| (q.0 - mx).powi(2)).sum();
    let slope = sxy / sxx;
    let icpt = my - slope * mx;
    let mid: Vec<f64> = pts
        .iter()
        .filter(|q| (q.0 - 0.5 * h).abs() < 0.5 * l0 + 1e-12)
        .map(|q| q.1 - (icpt + slope * q.0))
        .collect();
    let rms = (mid.iter().map(|d| d * d).sum::<f64>() / mid.len().max(1) as f64).sqrt();
    HydrostaticLine {
        slope,
        mid_rms: rms,
        mid_count: mid.len(),
        depth: h,
    }
}
