//! The pressure gradient that is the negative adjoint of the divergence (docs/method.md §3):
//! the pair sum `(P_i + P_j)` in place of the difference `(P_j − P_i)`. Not in the paper;
//! a switch (`pressure.gradient_form = "sum"`), off by default (docs/method.md §8).
//!
//! With `e_ij = r_ij w(r_ij) / r_ij²` (antisymmetric, `e_ji = −e_ij`), the divergence
//! is `D_i(u) = (d/n0) Σ_j (u_j − u_i)·e_ij`. Summed against any pressure field, pair by pair,
//!
//! ```text
//! Σ_i P_i D_i(u) = (d/n0) Σ_{pairs} (P_i + P_j) (u_j − u_i)·e_ij = −Σ_i u_i · G_i(P),
//! G_i(P) = (d/n0) Σ_j (P_i + P_j) e_ij,
//! ```
//!
//! so the correction `u − (dt/ρ) G(P)` does work `dt V Σ_i P_i D_i(u*)` (V = l0³) to first
//! order in dt: negative where a positive pressure meets compression, as a projection's
//! work should be. The plain difference form equals this one minus `2 P_i Σ_j e_ij`, a
//! force that draws particle i towards its denser side with the strength of its own
//! pressure. That term is the adjoint of nothing the PPE sees; without it the free drop's
//! spurious currents fall tenfold (docs/known-problems.md).
//!
//! The price is consistency: `G_i` of a constant pressure is `2P Σ_j e_ij`, zero only on a
//! symmetric neighbourhood, so a disordered arrangement under pressure is pushed back
//! towards order. That acts like a shear stiffness of the particle arrangement, of the
//! order of the pressure (docs/known-problems.md: the free drop's l = 2 mode runs 22 %
//! faster than Rayleigh's). Pair forces are antisymmetric, so linear momentum is conserved.
//!
//! The neighbours are those of the divergence: liquid and every wall particle, whether or
//! not it has a pressure row (a wall without one has `P_j = 0` and still pushes with
//! `P_i`), so that the identity above holds term by term. No M⁻¹: the corrected gradient
//! is not the adjoint of the divergence.

use super::monaghan2000::Repulsion;
use super::{Cloud, gradient_pair_sum};
use crate::kernel::LatticeConstants;
use crate::particles::Vec3;

/// `(d/n0) Σ_j [(P_i + P_j) + R_ij f_ij^n] r_ij / r_ij² w(r_ij)`: the negative adjoint of
/// the divergence, with the Monaghan repulsion of the difference form kept as it is there.
pub fn pressure_gradient(
    i: usize,
    nbrs: &[u32],
    c: &Cloud,
    p: &[f64],
    lc: &LatticeConstants,
    rep: &Repulsion,
) -> Vec3 {
    gradient_pair_sum(i, nbrs, c, lc, |j, r| p[i] + p[j] + rep.term(p[i], p[j], r))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::Radii;
    use crate::operators::koshizuka_oka1996 as ko;
    use crate::particles::Kind;

    /// `Σ_i u_i·G_i(P) = −Σ_i P_i D_i(u)` to round-off on a disordered cloud with walls at
    /// rest, for random pressures (zero on some particles, as on Dirichlet rows); the
    /// difference form (docs/method.md §8) breaks it at order one.
    #[test]
    fn the_sum_form_is_the_negative_adjoint_of_the_divergence() {
        let l0 = 1.0;
        let radii = Radii::new(l0, 2.1, 3.1, 2.1);
        let mut u = crate::test_rng::uniform(11);
        let mut pos = Vec::new();
        let mut kind = Vec::new();
        for x in 0..7 {
            for y in 0..7 {
                for z in 0..7 {
                    let jitter = Vec3::new(u() - 0.5, u() - 0.5, u() - 0.5) * 0.3;
                    pos.push(Vec3::new(x as f64, y as f64, z as f64) + jitter);
                    // The bottom layer is wall, the one below it dummy (no pressure).
                    kind.push(match z {
                        0 => Kind::Dummy,
                        1 => Kind::Wall,
                        _ => Kind::Fluid,
                    });
                }
            }
        }
        let n = pos.len();
        let vel: Vec<Vec3> = (0..n)
            .map(|i| match kind[i] {
                Kind::Fluid => Vec3::new(u() - 0.5, u() - 0.5, u() - 0.5),
                _ => Vec3::zeros(),
            })
            .collect();
        let press: Vec<f64> = (0..n)
            .map(|i| match kind[i] {
                Kind::Dummy => 0.0,
                _ if u() < 0.2 => 0.0,
                _ => 100.0 * u(),
            })
            .collect();
        let c = Cloud {
            pos: &pos,
            kind: &kind,
        };
        let all: Vec<u32> = (0..n as u32).collect();
        let lists: Vec<Vec<u32>> = (0..n)
            .map(|i| all.iter().copied().filter(|&j| j as usize != i).collect())
            .collect();
        let none = Repulsion {
            eps_neg: 0.0,
            eps_pos: 0.0,
            power: 4,
            w_l0: 1.0,
            re: radii.grad.re,
        };
        let lc = &radii.grad;
        let fluid = (0..n).filter(|&i| kind[i] == Kind::Fluid);
        let carriers = (0..n).filter(|&i| kind[i].carries_pressure());
        let pd: f64 = carriers
            .map(|i| press[i] * ko::divergence(i, &lists[i], &c, &vel, lc))
            .sum();
        let ug: f64 = fluid
            .clone()
            .map(|i| vel[i].dot(&pressure_gradient(i, &lists[i], &c, &press, lc, &none)))
            .sum();
        assert!(
            (ug + pd).abs() <= 1e-12 * pd.abs(),
            "Σ u·G = {ug}, −Σ P D = {}",
            -pd
        );
        let difference: f64 = fluid
            .map(|i| {
                let g = crate::operators::iribe_nakaza2010::pressure_gradient(
                    i, &lists[i], &c, &press, lc, &none, false,
                );
                vel[i].dot(&g)
            })
            .sum();
        assert!(
            (difference + pd).abs() > 0.1 * pd.abs(),
            "the difference form is adjoint too: {difference} vs {}",
            -pd
        );
    }
}
