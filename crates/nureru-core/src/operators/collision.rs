//! Pairwise collision model of standard MPS (Koshizuka et al.), docs/method.md §10. Its place in
//! the step (docs/method.md §4) is that of the public MPS-Basic code: predictor, collision,
//! number density, PPE.
//!
//! Not part of the paper. Free-surface particles carry P = 0 and feel no pressure force from
//! each other, so two of them can drift onto each other until `r_ij/r_ij²` of the gradient
//! blows up. Pairs closer than `distance` that still approach exchange momentum inelastically
//! (restitution `e`); a solid neighbour acts as an infinite mass at rest.

use crate::particles::{Kind, Vec3};

/// Collision parameters.
#[derive(Debug, Clone, Copy)]
pub struct Collision {
    /// Fluid pairs closer than this [m] collide (scenario default 0.8 l0).
    pub distance: f64,
    /// A fluid particle closer than this [m] to a solid particle collides with it.
    pub wall_distance: f64,
    /// Coefficient of restitution (default 0.2).
    pub restitution: f64,
}

impl Collision {
    /// Velocity change of fluid particle i from all its colliding neighbours (Jacobi form:
    /// every particle reads the velocities of the start of the collision stage).
    pub fn velocity_change(
        &self,
        i: usize,
        nbrs: &[u32],
        pos: &[Vec3],
        vel: &[Vec3],
        kind: &[Kind],
    ) -> Vec3 {
        let mut du = Vec3::zeros();
        let d2_fluid = self.distance * self.distance;
        let d2_wall = self.wall_distance * self.wall_distance;
        for &j in nbrs {
            let j = j as usize;
            let r = pos[j] - pos[i];
            let rr = r.norm_squared();
            let d2 = if kind[j] == Kind::Fluid {
                d2_fluid
            } else {
                d2_wall
            };
            if rr >= d2 || rr == 0.0 {
                continue;
            }
            let e = r / rr.sqrt();
            let vn = (vel[i] - vel[j]).dot(&e);
            if vn <= 0.0 {
                continue;
            }
            // Equal masses share the impulse; a solid is an infinite mass.
            let share = if kind[j] == Kind::Fluid { 0.5 } else { 1.0 };
            du -= e * ((1.0 + self.restitution) * share * vn);
        }
        du
    }
}
