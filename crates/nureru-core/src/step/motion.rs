//! Boundaries with a prescribed motion (docs/method.md §2.1): a solid particle with a
//! velocity translates with it, `r_j ← r_j + dt u_j`, at the end of each step, so that the
//! whole step (its neighbour lists, forces, PPE and correction) sees the walls at r^k and
//! their velocity u_j. The liquid feels a moving wall through what already reads a wall's
//! velocity: the viscous Laplacian (no slip), the collisions (relative approach) and the
//! wetting models' pair forces (positions). Fixed solids (u_j = 0) never take this path.

use super::neighbours::StaticLists;
use super::{SimError, Simulation};
use crate::neighbors::Bins;
use rayon::prelude::*;

impl Simulation {
    /// True when some solid has a prescribed velocity (its positions change every step).
    pub fn boundaries_move(&self) -> bool {
        self.moving
    }

    /// A moving solid particle that this step would carry out of the domain stops the run
    /// (the state restored to the start of the step, like a divergence).
    pub(super) fn boundaries_stay_inside(&self, dt: f64) -> Result<(), SimError> {
        if !self.moving {
            return Ok(());
        }
        let (p, (lo, hi)) = (&self.particles, self.domain);
        let out = (p.n_fluid()..p.len()).into_par_iter().find_first(|&j| {
            let x = p.pos[j] + p.vel[j] * dt;
            (0..3).any(|a| !(x[a] >= lo[a] && x[a] <= hi[a])) || self.grid.cell_of(&x).is_none()
        });
        match out {
            None => Ok(()),
            Some(j) => Err(SimError::BoundaryLeft {
                step: self.steps + 1,
                time: self.time,
                particle: p.id[j],
            }),
        }
    }

    /// Carry every moving solid particle one step along its velocity and add the largest
    /// displacement to the Verlet candidates' account (they are renewed once it reaches half
    /// the skin, `neighbours.rs`).
    pub(super) fn move_boundaries(&mut self, dt: f64) {
        if !self.moving {
            return;
        }
        let nf = self.particles.n_fluid();
        let p = &mut self.particles;
        let mut fastest: f64 = 0.0;
        for (x, u) in p.pos[nf..].iter_mut().zip(&p.vel[nf..]) {
            *x += u * dt;
            fastest = fastest.max(u.norm());
        }
        self.candidates.solid_shift += fastest * dt;
    }

    /// What the cell search (`neighbours.rs`) assumes of static solids, renewed for moving ones:
    /// their bins, the walls' solid neighbours (two boundaries may move against each
    /// other) and the consistent projection's wall normals.
    pub(super) fn refresh_moving_solids(&mut self) {
        let (nf, n) = (self.particles.n_fluid(), self.particles.len());
        self.solid_bins = Bins::build(&self.grid, &self.particles.pos, nf..n);
        self.candidates.solid = StaticLists::default();
        self.candidates.solid_shift = 0.0;
        if !self.solid_normal.is_empty() {
            self.solid_normal =
                super::consistent::solid_normals(&self.particles, self.radii.grad.re);
        }
    }
}
