//! Free-surface particles of the PPE (Dirichlet P = 0), docs/method.md §7:
//! `n*_i < β n0  AND  MarroneSurface(i)`, both evaluated at the predicted positions r*.
//!
//! Interpretation: a particle with n* below `beta_low · n0` (0.8; a flat surface has 0.74, the
//! layer below it 0.9993) is Dirichlet without the geometric test. In splashes the umbrella
//! of a scattered particle is rarely empty; left as a PPE row with only Dirichlet
//! neighbours it took 37 kPa from a converging jet and diverged the dam break.
//!
//! Departure (docs/method.md §7): the normal is computed from all particles, but the umbrella
//! scan looks for *liquid* particles only. With solids in the scan, a liquid particle at the
//! contact line of a dry wall that rises above the liquid (tank walls, the dam-break front)
//! sees the dry wall in its umbrella, is not made Dirichlet, gets a strongly negative
//! (clipped) pressure from its number-density deficit and pulls the surface apart; the
//! hydrostatic tank diverged after ~600 steps that way.

pub mod marrone2010;

use crate::kernel::LatticeConstants;
use crate::operators::{Among, Cloud};

/// Parameters of the Dirichlet test.
#[derive(Debug, Clone, Copy)]
pub struct DirichletTest {
    /// β (0.97).
    pub beta: f64,
    /// Apply Marrone's test as the auxiliary condition; false = number density only.
    pub marrone: bool,
    /// Below `beta_low · n0` the particle is Dirichlet without the geometric test.
    pub beta_low: f64,
    /// Marrone scan radius h [m].
    pub h: f64,
}

impl DirichletTest {
    /// Whether particle i gets P = 0. `n_star` is its number density at r* (radius of `nd`),
    /// `nbrs` its neighbours within the gradient radius `grad` used by Marrone's test.
    pub fn is_dirichlet(
        &self,
        i: usize,
        n_star: f64,
        nbrs: &[u32],
        c: &Cloud,
        nd: &LatticeConstants,
        grad: &LatticeConstants,
    ) -> bool {
        n_star < self.beta * nd.n0
            && (!self.marrone
                || n_star < self.beta_low * nd.n0
                || marrone2010::is_surface(i, nbrs, c, grad, self.h, Among::Liquid))
    }
}
