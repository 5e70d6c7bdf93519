//! Ishii & Sugii (2012) surface-tension force, eq. (37):
//! `F_i^surf = S_i (d/V0) [1 / ((1/N) Σ_j sin φ_ij) − 1] F_i`,
//! with the readings of docs/method.md §11.5 (A15, A16): φ_ij is the angle between n_i^in and the
//! direction e_ij to neighbour j, the sum runs over the N free-surface liquid neighbours
//! within r_e^st, `S_i = sign(Σ_j (r_j − r_i)·n_i^in)` (+1 convex, +1 when the sum is 0),
//! V0 = l0³ and `<sin φ>` is clamped at 0.5 (bracket ≤ 1), the clamped particles counted.

use super::classify::Local;
use crate::kernel::weight;
use crate::operators::Cloud;
use crate::particles::Vec3;
use rayon::prelude::*;

/// Lower clamp of `<sin φ>` (docs/method.md §11.5: pinching necks, touching drops).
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
/// (`locals[j].class.is_surface()`) within `re` in `all(i)`. The factor is averaged over i
/// (weight 1) and those neighbours (the kernel weight of eq. 4): a departure that removes the
/// lattice noise of the per-particle `<sin φ>` (docs/method.md §11.5). Returns the forces and
/// the number of clamped particles.
pub fn forces<'a>(
    locals: &[Local],
    normal: impl Fn(usize) -> Vec3 + Sync,
    potential: impl Fn(usize) -> Option<Vec3> + Sync,
    all: impl Fn(usize) -> &'a [u32] + Sync,
    c: &Cloud,
    (l0, re): (f64, f64),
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
