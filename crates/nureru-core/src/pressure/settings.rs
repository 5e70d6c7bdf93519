//! `[pressure]`: the settings of the pressure step (PPE, solver, free-surface test,
//! collisions), read from a scenario and handed to the time step as they are.

use serde::{Deserialize, Serialize};

/// `pressure.solver`: the linear solver of the Laplacian PPE.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Solver {
    /// Jacobi-preconditioned CG (deterministic for any thread count).
    PcgJacobi,
    /// Algebraic-multigrid-preconditioned CG (feature `amg`).
    AmgCg,
}

/// `pressure.gradient_form`: which pressure step the time step takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GradientForm {
    /// The Laplacian PPE and the P_j − P_i gradient (docs/method.md §6–§8).
    Difference,
    /// The consistent projection (docs/method.md §9).
    Consistent,
}

/// `[pressure]`: PPE (docs/method.md §6, §7) and PCG.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PressureParams {
    /// Linear solver: `pcg-jacobi` (default, deterministic for any thread count) or
    /// `amg-cg` (algebraic-multigrid-preconditioned CG, feature `amg`).
    pub solver: Solver,
    /// Relative residual ‖r‖/‖b‖ at which PCG stops.
    pub tolerance: f64,
    /// Iteration cap of PCG.
    pub max_iterations: u32,
    /// Tanaka–Masunaga relaxation γ_TM (docs/method.md §6: 0.05).
    pub gamma_tm: f64,
    /// Keep the γ_TM density-error term of eq. (L7) on rows with a free-surface (Dirichlet)
    /// liquid neighbour, where n^k < n0 comes from the truncated neighbourhood rather than
    /// from expansion (true: docs/method.md §6 as written; false leaves it out there).
    pub gamma_tm_near_surface: bool,
    /// Quasi-compressibility α [1/Pa] (4.5e-10).
    pub compressibility: f64,
    /// Free-surface threshold β: n* < β n0 (0.97).
    pub beta: f64,
    /// Combine the number-density test with Marrone's geometric test (I3).
    pub marrone: bool,
    /// Below `beta_low · n0` a particle is Dirichlet whatever Marrone's test says (0 = off).
    pub beta_low: f64,
    /// Marrone scan radius h in l0 (docs/method.md §7: 1.05).
    pub marrone_h: f64,
    /// Clip negative pressures to 0 after the solve (docs/method.md §6).
    pub clip_negative: bool,
    /// Monaghan repulsion for negative pressures ε₋ (I2: 0.2).
    pub monaghan_eps_neg: f64,
    /// Monaghan repulsion for positive pressures ε₊ (I2: 0.01).
    pub monaghan_eps_pos: f64,
    /// Monaghan exponent n (I2: 4).
    pub monaghan_power: i32,
    /// Use the Iribe–Nakaza corrective matrix M^{-1} in the pressure gradient (L6);
    /// false gives the plain Koshizuka–Oka gradient (L2).
    pub corrected_gradient: bool,
    /// Pressure step: `"difference"` (the Laplacian PPE with the P_j − P_i gradient,
    /// docs/method.md §6–§8) or `"consistent"` (the projection whose gradient is the negative
    /// adjoint of its divergence, docs/method.md §9).
    pub gradient_form: GradientForm,
    /// Weight β of the pair-Laplacian pressure stabilisation of the consistent projection
    /// (`crate::pressure::projection::Operator::normal_mul_into`; 0 = off; 1 by default).
    pub stabilisation: f64,
    /// Collision distance in l0 for the pairwise collision model (0 = off; not in the
    /// paper, standard MPS practice, see `operators::collision`).
    pub collision_distance: f64,
    /// Collision distance in l0 for a fluid particle approaching a solid (wall, dummy or
    /// structure) particle (0 = off). Separate from `collision_distance` so that the wall's
    /// hollows can be closed to fluid particles without changing fluid–fluid contacts.
    pub wall_collision_distance: f64,
    /// Coefficient of restitution of the collision model.
    pub collision_restitution: f64,
}

impl Default for PressureParams {
    fn default() -> Self {
        Self {
            solver: Solver::PcgJacobi,
            tolerance: 1e-8,
            max_iterations: 2000,
            gamma_tm: 0.05,
            gamma_tm_near_surface: true,
            compressibility: 4.5e-10,
            beta: 0.97,
            marrone: true,
            beta_low: 0.8,
            marrone_h: 1.05,
            clip_negative: true,
            monaghan_eps_neg: 0.2,
            monaghan_eps_pos: 0.01,
            monaghan_power: 4,
            corrected_gradient: true,
            gradient_form: GradientForm::Difference,
            stabilisation: 1.0,
            collision_distance: 0.8,
            wall_collision_distance: 0.9,
            collision_restitution: 0.2,
        }
    }
}
