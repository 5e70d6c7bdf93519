//! Monaghan (2000) artificial repulsion in its MPS form, docs/method.md §8.
//!
//! The pair term `R_ij f_ij^n` is added inside the pressure difference of the gradient, so a
//! positive value always pushes i away from j.

use crate::kernel::weight;

/// Coefficients of the repulsion.
#[derive(Debug, Clone, Copy)]
pub struct Repulsion {
    /// ε₋ for pairs with a negative pressure (0.2).
    pub eps_neg: f64,
    /// ε₊ for pairs with both pressures ≥ 0 (0.01, Gray et al. 2001).
    pub eps_pos: f64,
    /// Exponent n of f_ij (4).
    pub power: i32,
    /// w(l0) for the gradient radius, so that f_ij = w(r)/w(l0).
    pub w_l0: f64,
    /// Gradient radius [m].
    pub re: f64,
}

impl Repulsion {
    /// `R_ij f_ij^n` [Pa] of the pressure gradient for pressures `pi`, `pj` at distance `r`.
    #[inline]
    pub fn term(&self, pi: f64, pj: f64, r: f64) -> f64 {
        let rij = if pi < 0.0 || pj < 0.0 {
            self.eps_neg * (pi.min(0.0).abs() + pj.min(0.0).abs())
        } else {
            self.eps_pos * (pi + pj)
        };
        if rij == 0.0 {
            return 0.0;
        }
        let f = weight(r, self.re) / self.w_l0;
        // powi with a run-time exponent is a library call; n = 4 (the default) is two
        // squarings, the same product powi forms.
        let fn_ = if self.power == 4 {
            let f2 = f * f;
            f2 * f2
        } else {
            f.powi(self.power)
        };
        rij * fn_
    }
}
