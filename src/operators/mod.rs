//! MPS particle operators (METHOD §4.2–§4.3, §7.1.2).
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

/// Moment (corrective) matrix, eqs. (24) / (L5):
/// `M_i = (d/n0) Σ (r_ij ⊗ r_ij) / r_ij² · w(r_ij)`.
pub fn moment_matrix(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    among: Among,
    lc: &LatticeConstants,
) -> Matrix3<f64> {
    let mut m = Matrix3::zeros();
    for_each_pair(i, nbrs, c, among, lc.re, |_, r, d, w| {
        m += (r * r.transpose()) * (w / (d * d));
    });
    m * (3.0 / lc.n0)
}

/// Smallest eigenvalue of a symmetric 3×3 matrix (nalgebra's symmetric eigen-solver; METHOD
/// §7.1.2 allows it in place of the Jacobi sweeps).
pub fn min_eigenvalue(m: &Matrix3<f64>) -> f64 {
    m.symmetric_eigenvalues().min()
}
