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

/// Moment (corrective) matrix, eqs. (24) / (L5):
/// `M_i = (d/n0) Σ (r_ij ⊗ r_ij) / r_ij² · w(r_ij)`.
pub fn moment_matrix(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    among: Among,
    lc: &LatticeConstants,
) -> Matrix3<f64> {
    let (pos, kind, re) = (c.pos, c.kind, lc.re);
    let mut m = Matrix3::zeros();
    for &j in nbrs {
        let j = j as usize;
        if !among.admits(kind[j]) {
            continue;
        }
        let r = pos[j] - pos[i];
        let r2 = r.norm_squared();
        let w = weight(r2.sqrt(), re);
        if w > 0.0 {
            m += (r * r.transpose()) * (w / r2);
        }
    }
    m * (3.0 / lc.n0)
}

/// Smallest eigenvalue of a symmetric 3×3 matrix (nalgebra's symmetric eigen-solver; METHOD
/// §7.1.2 allows it in place of the Jacobi sweeps).
pub fn min_eigenvalue(m: &Matrix3<f64>) -> f64 {
    m.symmetric_eigenvalues().min()
}
