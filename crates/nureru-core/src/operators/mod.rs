//! MPS particle operators (docs/method.md §3, §7, §8, §11.3).
//!
//! All operators take the neighbour indices of one particle and read positions, velocities,
//! pressures and kinds from slices; they are pure and run in parallel over particles.

pub mod collision;
pub mod iribe_nakaza2010;
pub mod koshizuka_oka1996;
pub mod monaghan2000;

use crate::kernel::{LatticeConstants, weight};
use crate::particles::{Kind, Vec3};
use nalgebra::Matrix3;

/// Positions and kinds of all particles, as read by the operators.
#[derive(Clone, Copy)]
pub struct Cloud<'a> {
    /// Positions.
    pub pos: &'a [Vec3],
    /// Kinds.
    pub kind: &'a [Kind],
}

/// Which neighbours an operator sums over.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Among {
    /// Every particle (liquid, wall, dummy): number density, moment matrix for detection.
    All,
    /// Pressure-carrying particles (liquid, wall): gradient, divergence, Laplacian.
    PressureCarrying,
    /// Liquid particles only.
    Liquid,
}

impl Among {
    /// Whether a neighbour of this kind is included.
    #[inline]
    pub fn admits(self, k: Kind) -> bool {
        match self {
            Among::All => true,
            Among::PressureCarrying => k.carries_pressure(),
            Among::Liquid => k == Kind::Fluid,
        }
    }
}

/// Call `f(j, r_ij, |r_ij|, w(|r_ij|))` for every neighbour j admitted by `among` with a
/// non-zero weight for radius `re` (r_ij = r_j − r_i). All pair sums of the operators use it.
#[inline]
pub fn for_each_pair(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    among: Among,
    re: f64,
    mut f: impl FnMut(usize, Vec3, f64, f64),
) {
    let p = c.pos[i];
    for &j in nbrs {
        let j = j as usize;
        if !among.admits(c.kind[j]) {
            continue;
        }
        let r = c.pos[j] - p;
        let d = r.norm();
        let w = weight(d, re);
        if w > 0.0 {
            f(j, r, d, w);
        }
    }
}

/// `(d/n0) Σ_j g(j, |r_ij|) r_ij / r_ij² w(r_ij)` over liquid and wall neighbours: the pair
/// sum of the gradients of docs/method.md §8 (plain, corrected, with repulsion).
pub fn gradient_pair_sum(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    lc: &LatticeConstants,
    g: impl Fn(usize, f64) -> f64,
) -> Vec3 {
    let mut s = Vec3::zeros();
    for_each_pair(i, nbrs, c, Among::PressureCarrying, lc.re, |j, r, d, w| {
        s += r * (g(j, d) * w / (d * d));
    });
    s * (3.0 / lc.n0)
}

/// Moment (corrective) matrix, eq. (24) and Iribe–Nakaza's M_i (docs/method.md §7, §8):
/// `M_i = (d/n0) Σ (r_ij ⊗ r_ij) / r_ij² · w(r_ij)`.
pub fn moment_matrix(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    among: Among,
    lc: &LatticeConstants,
) -> Matrix3<f64> {
    // The six distinct entries only (the full outer product costs nine products per pair).
    let [mut xx, mut yy, mut zz, mut xy, mut xz, mut yz] = [0.0; 6];
    for_each_pair(i, nbrs, c, among, lc.re, |_, r, d, w| {
        let s = w / (d * d);
        let (sx, sy) = (r.x * s, r.y * s);
        xx += r.x * sx;
        yy += r.y * sy;
        zz += r.z * r.z * s;
        xy += r.y * sx;
        xz += r.z * sx;
        yz += r.z * sy;
    });
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz) * (3.0 / lc.n0)
}

/// Smallest eigenvalue of a symmetric 3×3 matrix, in closed form (the trigonometric solution
/// of the characteristic cubic, in place of the paper's Jacobi sweeps: a departure,
/// docs/method.md §11.3). About ten times cheaper than an iterative solver; agrees with
/// nalgebra's symmetric eigen-solver to round-off (unit test).
pub fn min_eigenvalue(m: &Matrix3<f64>) -> f64 {
    let off = m[(0, 1)].powi(2) + m[(0, 2)].powi(2) + m[(1, 2)].powi(2);
    let q = (m[(0, 0)] + m[(1, 1)] + m[(2, 2)]) / 3.0;
    if off == 0.0 {
        return m[(0, 0)].min(m[(1, 1)]).min(m[(2, 2)]);
    }
    let (a, b, c) = (m[(0, 0)] - q, m[(1, 1)] - q, m[(2, 2)] - q);
    let p = ((a * a + b * b + c * c + 2.0 * off) / 6.0).sqrt();
    // det((M − qI)/p) / 2 = cos(3φ), clamped against round-off.
    let det = a * (b * c - m[(1, 2)].powi(2)) - m[(0, 1)] * (m[(0, 1)] * c - m[(1, 2)] * m[(0, 2)])
        + m[(0, 2)] * (m[(0, 1)] * m[(1, 2)] - b * m[(0, 2)]);
    let r = (det / (2.0 * p * p * p)).clamp(-1.0, 1.0);
    let phi = r.acos() / 3.0;
    q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_min_eigenvalue_matches_the_iterative_solver() {
        let mut u = crate::test_rng::uniform(7);
        let mut cases: Vec<Matrix3<f64>> = (0..2000)
            .map(|_| {
                let a = Matrix3::from_fn(|_, _| 2.0 * u() - 1.0);
                a * a.transpose() + Matrix3::identity() * (u() - 0.5)
            })
            .collect();
        // Degenerate ones: diagonal, repeated eigenvalues, rank one, a flat-surface M_i.
        cases.push(Matrix3::from_diagonal(&Vec3::new(0.7, 0.2, 1.1)));
        cases.push(Matrix3::identity() * 0.9);
        let v = Vec3::new(1.0, 2.0, -0.5);
        cases.push(v * v.transpose());
        cases.push(Matrix3::new(1.2, 0.0, 0.1, 0.0, 1.2, 0.1, 0.1, 0.1, 0.45));
        for m in cases {
            let want = m.symmetric_eigenvalues().min();
            let got = min_eigenvalue(&m);
            assert!(
                (got - want).abs() <= 1e-10 * (1.0 + m.norm()),
                "{m}: closed form {got}, iterative {want}"
            );
        }
    }
}
