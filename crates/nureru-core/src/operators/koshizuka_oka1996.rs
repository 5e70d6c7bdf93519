//! Standard MPS operators of Koshizuka & Oka (1996): number density, divergence, Laplacian
//! (docs/method.md §3) and the viscous term (docs/method.md §5).

use super::{Among, Cloud, for_each_pair};
use crate::kernel::{LatticeConstants, weight};
use crate::particles::Vec3;

/// Number density (docs/method.md §3): `n_i = Σ_{j≠i} w(r_ij)` over all neighbours.
pub fn number_density(i: usize, nbrs: &[u32], pos: &[Vec3], lc: &LatticeConstants) -> f64 {
    let (p, re) = (pos[i], lc.re);
    nbrs.iter()
        .map(|&j| weight((pos[j as usize] - p).norm(), re))
        .sum()
}

/// Divergence (docs/method.md §3): `(d/n0) Σ (u_j − u_i)·r_ij / r_ij² · w(r_ij)` over liquid
/// and wall neighbours (walls carry their prescribed velocity).
pub fn divergence(i: usize, nbrs: &[u32], c: &Cloud, vel: &[Vec3], lc: &LatticeConstants) -> f64 {
    let mut s = 0.0;
    for_each_pair(i, nbrs, c, Among::PressureCarrying, lc.re, |j, r, d, w| {
        s += (vel[j] - vel[i]).dot(&r) / (d * d) * w;
    });
    3.0 * s / lc.n0
}

/// Laplacian of a vector field (docs/method.md §3), coefficient `2d/(λ n0)`, over liquid and
/// wall neighbours. Times ν it is the viscous acceleration (docs/method.md §5).
pub fn laplacian_vec(i: usize, nbrs: &[u32], c: &Cloud, f: &[Vec3], lc: &LatticeConstants) -> Vec3 {
    let mut s = Vec3::zeros();
    for_each_pair(i, nbrs, c, Among::PressureCarrying, lc.re, |j, _, _, w| {
        s += (f[j] - f[i]) * w;
    });
    s * (6.0 / (lc.lambda * lc.n0))
}

/// Laplacian of a scalar field (docs/method.md §3), over liquid and wall neighbours.
pub fn laplacian(i: usize, nbrs: &[u32], c: &Cloud, f: &[f64], lc: &LatticeConstants) -> f64 {
    let mut s = 0.0;
    for_each_pair(i, nbrs, c, Among::PressureCarrying, lc.re, |j, _, _, w| {
        s += (f[j] - f[i]) * w;
    });
    s * (6.0 / (lc.lambda * lc.n0))
}
