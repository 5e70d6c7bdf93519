//! Iribe–Nakaza (2010) first-order-consistent pressure gradient (corrective matrix M_i), with
//! the Monaghan repulsion inside the pair difference (docs/method.md §8).

use super::monaghan2000::Repulsion;
use super::{Among, Cloud, gradient_pair_sum, min_eigenvalue, moment_matrix};
use crate::kernel::LatticeConstants;
use crate::particles::Vec3;
use nalgebra::Matrix3;

/// Below this smallest eigenvalue M_i is ill-conditioned and the plain Koshizuka–Oka gradient
/// is used (the safeguard of docs/method.md §8).
pub const MIN_EIGENVALUE: f64 = 0.2;

/// `M_i^{-1}`, or the identity where M_i is ill-conditioned (isolated or sparse particle).
/// M_i is summed over the same neighbours as the gradient (liquid and wall) so that the
/// corrected gradient is exact for linear fields; eq. (24)'s all-particle matrix would break
/// that exactness next to dummy particles (a departure, docs/method.md §8).
pub fn corrective_inverse(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    lc: &LatticeConstants,
) -> Matrix3<f64> {
    let m = moment_matrix(i, nbrs, c, Among::PressureCarrying, lc);
    // det ≥ 0.2 with eigenvalues ≲ 1.5 keeps λ_min well above the threshold; the eigen
    // solve is only needed for the few sparse neighbourhoods.
    if m.determinant() < 0.2 && min_eigenvalue(&m) < MIN_EIGENVALUE {
        return Matrix3::identity();
    }
    m.try_inverse().unwrap_or_else(Matrix3::identity)
}

/// Corrected gradient of a scalar (docs/method.md §8, no repulsion): exact for linear fields.
pub fn gradient(i: usize, nbrs: &[u32], c: &Cloud, f: &[f64], lc: &LatticeConstants) -> Vec3 {
    let minv = corrective_inverse(i, nbrs, c, lc);
    minv * gradient_pair_sum(i, nbrs, c, lc, |j, _| f[j] - f[i])
}

/// Pressure gradient with repulsion, docs/method.md §8 (with `corrected = false`: the plain
/// Koshizuka–Oka gradient + repulsion):
/// `M_i^{-1} (d/n0) Σ [(P_j − P_i) + R_ij f_ij^n] r_ij / r_ij² w(r_ij)`.
pub fn pressure_gradient(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    p: &[f64],
    lc: &LatticeConstants,
    rep: &Repulsion,
    corrected: bool,
) -> Vec3 {
    let minv = if corrected {
        corrective_inverse(i, nbrs, c, lc)
    } else {
        Matrix3::identity()
    };
    minv * gradient_pair_sum(i, nbrs, c, lc, |j, r| p[j] - p[i] + rep.term(p[i], p[j], r))
}
