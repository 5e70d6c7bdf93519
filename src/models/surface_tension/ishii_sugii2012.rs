//! Ishii & Sugii (2012) surface-tension force, METHOD eq. (37):
//! `F_i^surf = S_i (d/V0) [1 / ((1/N) Σ_j sin φ_ij) − 1] F_i`,
//! with the readings of METHOD §7.6 (A15, A16): φ_ij is the angle between n_i^in and the
//! direction e_ij to neighbour j, the sum runs over the N free-surface liquid neighbours
//! within r_e^st, `S_i = sign(Σ_j (r_j − r_i)·n_i^in)` (+1 convex, +1 when the sum is 0),
//! V0 = l0³ and `<sin φ>` is clamped at 0.5 (bracket ≤ 1), the clamped particles counted.

use super::classify::Local;
use crate::kernel::weight;
use crate::operators::Cloud;
use crate::particles::Vec3;
use rayon::prelude::*;

/// Lower clamp of `<sin φ>` (METHOD §7.6: pinching necks, touching drops).
pub const MIN_MEAN_SIN: f64 = 0.5;

/// The scalar factor of eq. (37) for one surface particle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curvature {
    /// `S_i (d/V0) (1/<sin φ> − 1)` [1/m³]; multiply by F_i [N] for a force per volume.
    pub factor: f64,
    /// `<sin φ>` before the clamp (1 on a flat surface); NaN without surface neighbours.
    pub mean_sin: f64,
    /// Whether the clamp acted.
    pub clamped: bool,
}

impl Curvature {
    /// No surface neighbours / not a surface particle: no force.
    pub const NONE: Curvature = Curvature {
        factor: 0.0,
        mean_sin: f64::NAN,
        clamped: false,
    };
}

/// Eq. (37) factor of particle i at `p` with inward normal `n_in`, from the positions of its
/// free-surface liquid neighbours within r_e^st (`surface_nbrs`); `l0` the spacing.
pub fn curvature(
    p: &Vec3,
    n_in: &Vec3,
    surface_nbrs: impl Iterator<Item = Vec3>,
    l0: f64,
) -> Curvature {
    let (mut sum_sin, mut side, mut n) = (0.0, 0.0, 0usize);
    for q in surface_nbrs {
        let r = q - p;
        let d = r.norm();
        if d == 0.0 {
            continue;
        }
        // |n × r| / d rather than |n × (r/d)|: one division instead of three.
        sum_sin += n_in.cross(&r).norm() / d;
        side += r.dot(n_in);
        n += 1;
    }
    if n == 0 {
        return Curvature::NONE;
    }
    let mean_sin = sum_sin / n as f64;
    let clamped = mean_sin < MIN_MEAN_SIN;
    let s = if side < 0.0 { -1.0 } else { 1.0 };
    Curvature {
        factor: s * 3.0 / l0.powi(3) * (1.0 / mean_sin.max(MIN_MEAN_SIN) - 1.0),
        mean_sin,
        clamped,
    }
}

/// Eq. (37) on every liquid particle: `F^surf_i = factor_i F_i` [N/m³] for the particles
/// where `potential(i)` gives F_i [N], with the curvature factor computed from the normal
/// `normal(i)` (n^in of eq. 23 for the paper's models) and the free-surface neighbours
/// (`locals[j].class.is_surface()`) within `re` in `all(i)`. With `smooth` the factor is
/// averaged over i and those neighbours with the kernel weight of eq. (4) (a deviation that
/// removes the lattice noise of the per-particle `<sin φ>`). Returns the forces and the
/// number of clamped particles.
pub fn forces<'a>(
    locals: &[Local],
    normal: impl Fn(usize) -> Vec3 + Sync,
    potential: impl Fn(usize) -> Option<Vec3> + Sync,
    all: impl Fn(usize) -> &'a [u32] + Sync,
    c: &Cloud,
    (l0, re): (f64, f64),
    smooth: bool,
) -> (Vec<Vec3>, usize) {
    let surface_nbrs = |i: usize| {
        let p = c.pos[i];
        all(i).iter().map(|&j| j as usize).filter(move |&j| {
            j < locals.len()
                && j != i
                && locals[j].class.is_surface()
                && (c.pos[j] - p).norm() <= re
        })
    };
    let k: Vec<Curvature> = (0..locals.len())
        .into_par_iter()
        .map(|i| {
            if !locals[i].class.is_surface() {
                return Curvature::NONE;
            }
            let nbrs = surface_nbrs(i).map(|j| c.pos[j]);
            curvature(&c.pos[i], &normal(i), nbrs, l0)
        })
        .collect();
    let f = (0..locals.len())
        .into_par_iter()
        .map(|i| {
            let Some(f) = potential(i) else {
                return Vec3::zeros();
            };
            if !smooth {
                return f * k[i].factor;
            }
            let (mut sum, mut wsum) = (k[i].factor, 1.0);
            for j in surface_nbrs(i) {
                let w = weight((c.pos[j] - c.pos[i]).norm(), re);
                sum += w * k[j].factor;
                wsum += w;
            }
            f * (sum / wsum)
        })
        .collect();
    (f, k.iter().filter(|k| k.clamped).count())
}

/// Eq. (37)'s force spread over the interface layer (`[wetting] force_spread`, a deviation):
/// the force `f[i]` of each particle is shared among i and its liquid neighbours j within
/// `re` (those with `receives(j)`) in the proportions `w(r_ij) / W_i`, `W_i = 1 + Σ_j w(r_ij)`
/// (eq. 4 weights, 1 for i itself), so the total force is kept. The paper puts all of it on
/// the free-surface particle i, whose pressure is the Dirichlet 0 of the PPE: the projection
/// can then balance it only through the pressure of the layer below, a step from 0 to the
/// Laplace pressure over one l0 that the gradient resolves differently at every particle.
/// Spread as a force density over a layer (the thickness h of eq. 37's first line), it
/// reaches particles that carry a PPE unknown, and the pressure balances it there. `nbrs(i)`
/// must be symmetric among the liquid particles `0..f.len()`; a particle that does not
/// receive keeps no share, and one with nobody to receive keeps its own force.
pub fn spread_over_layer<'a>(
    f: &[Vec3],
    receives: impl Fn(usize) -> bool + Sync,
    nbrs: impl Fn(usize) -> &'a [u32] + Sync,
    pos: &[Vec3],
    re: f64,
) -> Vec<Vec3> {
    let n = f.len();
    let shares = |i: usize| {
        nbrs(i).iter().filter_map(move |&j| {
            let j = j as usize;
            if j >= n || j == i {
                return None;
            }
            let w = weight((pos[j] - pos[i]).norm(), re);
            (w > 0.0).then_some((j, w))
        })
    };
    // W_i of every particle that has a force to share.
    let total: Vec<f64> = (0..n)
        .into_par_iter()
        .map(|i| {
            if f[i] == Vec3::zeros() {
                return 0.0;
            }
            let own = if receives(i) { 1.0 } else { 0.0 };
            own + shares(i)
                .filter(|&(j, _)| receives(j))
                .map(|(_, w)| w)
                .sum::<f64>()
        })
        .collect();
    (0..n)
        .into_par_iter()
        .map(|j| {
            // Its own share (all of its force when nobody can take any), then its
            // neighbours' shares.
            let mut out = if total[j] > 0.0 {
                if receives(j) {
                    f[j] / total[j]
                } else {
                    Vec3::zeros()
                }
            } else {
                f[j]
            };
            if receives(j) {
                for (i, w) in shares(j) {
                    if total[i] > 0.0 {
                        out += f[i] * (w / total[i]);
                    }
                }
            }
            out
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Spreading keeps the total force, gives non-receivers nothing and leaves a lone
    /// particle's force where it is.
    #[test]
    fn spreading_keeps_the_total_force() {
        let pos: Vec<Vec3> = (0..5).map(|i| Vec3::new(i as f64, 0.0, 0.0)).collect();
        let pos = [pos, vec![Vec3::new(50.0, 0.0, 0.0)]].concat();
        let f = [
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::zeros(),
            Vec3::new(2.0, -1.0, 0.5),
            Vec3::zeros(),
            Vec3::zeros(),
            Vec3::new(0.0, 3.0, 0.0),
        ];
        let lists: Vec<Vec<u32>> = (0..6)
            .map(|i| (0..6u32).filter(|&j| j != i as u32).collect())
            .collect();
        let receives = |j: usize| j != 3;
        let out = spread_over_layer(&f, receives, |i| &lists[i], &pos, 2.1);
        let sum = |v: &[Vec3]| v.iter().sum::<Vec3>();
        assert!((sum(&out) - sum(&f)).norm() < 1e-12, "{:?}", sum(&out));
        assert_eq!(out[3], Vec3::zeros());
        assert_eq!(out[5], f[5]);
        // Particle 1 sits within 2.1 of both forces and takes a share of each.
        assert!(out[1].x > 0.0 && out[1].z > 0.0, "{:?}", out[1]);
        // Particle 0's own share: 1 / (1 + w(1) + w(2)).
        let w = |r: f64| weight(r, 2.1);
        let own = f[0] / (1.0 + w(1.0) + w(2.0));
        let from_2 = f[2] * (w(2.0) / (1.0 + w(1.0) + w(2.0) + w(2.0)));
        assert!((out[0] - own - from_2).norm() < 1e-12, "{:?}", out[0]);
    }
}
