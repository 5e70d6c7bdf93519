//! Step 8 of docs/method.md §4 (and §15), the run's safeguards: a diverged step is detected
//! (NaN, or a particle faster than the blow-up limit) so that the caller can restore the last
//! good state, and fluid particles that left the domain are removed.

use super::{SimError, Simulation};
use crate::models::SurfaceReport;
use crate::neighbors::Bins;
use rayon::prelude::*;

impl Simulation {
    /// Step 8: NaN or a speed above `blowup_courant · l0/dt` is a divergence.
    pub(super) fn check_state(&self, dt: f64) -> Result<(), SimError> {
        let p = &self.particles;
        let limit = self.settings.blowup_courant * self.radii.l0 / dt;
        let bad = (0..p.n_fluid()).into_par_iter().find_first(|&i| {
            let (u, x) = (p.vel[i], p.pos[i]);
            u.norm().is_nan()
                || u.norm() > limit
                || !x.iter().all(|c| c.is_finite())
                || !p.press[i].is_finite()
        });
        match bad {
            None => Ok(()),
            Some(i) => {
                let u = p.vel[i].norm();
                let reason = if u.is_finite()
                    && p.pos[i].iter().all(|c| c.is_finite())
                    && p.press[i].is_finite()
                {
                    format!(
                        "moves at {u:.3e} m/s, above the blow-up limit {limit:.3e} m/s (Courant {:.2})",
                        u * dt / self.radii.l0
                    )
                } else {
                    "has a non-finite position, velocity or pressure (NaN)".to_string()
                };
                Err(SimError::Diverged {
                    step: self.steps + 1,
                    time: self.time,
                    particle: p.id[i],
                    reason,
                })
            }
        }
    }

    /// Remove fluid particles outside the domain; returns how many.
    pub(super) fn remove_escaped(&mut self) -> usize {
        let (lo, hi) = self.domain;
        let p = &self.particles;
        let out: Vec<bool> = (0..p.n_fluid())
            .map(|i| {
                (0..3).any(|a| !(p.pos[i][a] >= lo[a] && p.pos[i][a] <= hi[a]))
                    || self.grid.cell_of(&p.pos[i]).is_none()
            })
            .collect();
        if !out.iter().any(|&o| o) {
            return 0;
        }
        let keep: Vec<bool> = (0..self.particles.len())
            .map(|i| i >= out.len() || !out[i])
            .collect();
        let removed = self.particles.remove_fluid(&out);
        self.surface = SurfaceReport::default();
        let (nf, n) = (self.particles.n_fluid(), self.particles.len());
        self.solid_bins = Bins::build(&self.grid, &self.particles.pos, nf..n);
        let filt = |v: &mut Vec<f64>| {
            let mut k = keep.iter();
            v.retain(|_| *k.next().unwrap_or(&true));
        };
        filt(&mut self.number_density);
        let mut k = keep.iter();
        self.free_surface.retain(|_| *k.next().unwrap_or(&true));
        removed
    }
}
