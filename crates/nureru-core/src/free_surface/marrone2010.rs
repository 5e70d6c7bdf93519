//! Marrone et al. (2010) geometric ("umbrella") free-surface test in its 3-D form, with the MPS
//! normal of eqs. (25)–(27) (docs/method.md §7; the wetting classes use it too, §11.3).

use crate::kernel::{LatticeConstants, weight};
use crate::operators::{Among, Cloud, moment_matrix};
use crate::particles::Vec3;
use nalgebra::Matrix3;

/// Below this determinant M_i counts as singular (isolated particle → free surface).
const SINGULAR_DET: f64 = 1e-12;
/// Below this |ν_i| the neighbourhood is symmetric: interior (docs/method.md §7).
const SYMMETRIC_NU: f64 = 1e-8;

/// Result of the normal computation (25)–(27).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Normal {
    /// Outward unit normal.
    Unit(Vec3),
    /// |ν_i| vanishes: symmetric neighbourhood, interior.
    Symmetric,
    /// M_i is singular (isolated particle).
    Singular,
}

/// Outward unit normal n_i of eqs. (25)–(27), `ν_i = −M_i^{-1} b_i`, over all neighbours.
///
/// `Normal::Symmetric`: no normal (interior); `Normal::Singular`: M_i cannot be inverted.
pub fn normal(i: usize, nbrs: &[u32], c: &Cloud, lc: &LatticeConstants) -> Normal {
    normal_with_moments(&moment_matrix(i, nbrs, c, Among::All, lc), i, nbrs, c, lc)
}

/// [`normal`] from an M_i (eq. 24, all neighbours) the caller already has.
pub fn normal_with_moments(
    m: &Matrix3<f64>,
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    lc: &LatticeConstants,
) -> Normal {
    if m.determinant().abs() < SINGULAR_DET {
        return Normal::Singular;
    }
    let Some(minv) = m.try_inverse() else {
        return Normal::Singular;
    };
    let mut b = Vec3::zeros();
    for &j in nbrs {
        let r = c.pos[j as usize] - c.pos[i];
        let d = r.norm();
        b += r * (weight(d, lc.re) / d);
    }
    b /= lc.n0;
    let nu = -(minv * b);
    let len = nu.norm();
    if len < SYMMETRIC_NU {
        Normal::Symmetric
    } else {
        Normal::Unit(nu / len)
    }
}

/// Umbrella test: with `T = r_i + h n_i`, particle i is on the free surface iff no
/// neighbour of the set `scan` lies in the scan region (the cone of half-angle π/4 about n_i
/// near i, the ball of radius h about T farther out). `h` in metres (1.05 l0, docs/method.md §7).
pub fn umbrella_is_empty(i: usize, n: &Vec3, nbrs: &[u32], c: &Cloud, h: f64, scan: Among) -> bool {
    let t = c.pos[i] + n * h;
    let near = std::f64::consts::SQRT_2 * h;
    nbrs.iter().all(|&j| {
        if !scan.admits(c.kind[j as usize]) {
            return true;
        }
        let pj = c.pos[j as usize];
        let rt = pj - t;
        if (pj - c.pos[i]).norm() >= near {
            rt.norm() >= h
        } else {
            let along = n.dot(&rt);
            along.abs() + (rt - n * along).norm() >= h
        }
    })
}

/// Marrone surface decision for particle i: normal from all neighbours within the gradient
/// radius (eqs. 24–27), umbrella scan over the neighbours of the set `scan`.
pub fn is_surface(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    lc: &LatticeConstants,
    h: f64,
    scan: Among,
) -> bool {
    decide(normal(i, nbrs, c, lc), i, nbrs, c, h, scan)
}

/// [`is_surface`] from an M_i (eq. 24, all neighbours) the caller already has.
pub fn is_surface_with_moments(
    m: &Matrix3<f64>,
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    lc: &LatticeConstants,
    (h, scan): (f64, Among),
) -> bool {
    decide(normal_with_moments(m, i, nbrs, c, lc), i, nbrs, c, h, scan)
}

fn decide(n: Normal, i: usize, nbrs: &[u32], c: &Cloud, h: f64, scan: Among) -> bool {
    match n {
        Normal::Singular => true,
        Normal::Symmetric => false,
        Normal::Unit(n) => umbrella_is_empty(i, &n, nbrs, c, h, scan),
    }
}
