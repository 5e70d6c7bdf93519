//! Step 1 of METHOD §9.1: the neighbour lists, filtered every step from Verlet candidates
//! that a cell search renews when a fluid particle has moved more than half the skin.

use super::Simulation;
use crate::neighbors::{Bins, NeighborLists};
use crate::particles::{Kind, Vec3};
use crate::pressure::tanaka_masunaga2010::NO_ROW;
use rayon::prelude::*;

impl Simulation {
    /// Step 1 (public for benchmarks): the exact neighbour lists of every fluid particle,
    /// then of every wall particle within reach of fluid, filtered from the Verlet candidates
    /// (rebuilt by a cell search first when a fluid particle has moved more than half the
    /// skin, or the fluid changed).
    pub fn search_neighbours(&mut self) {
        let nf = self.particles.n_fluid();
        let half_skin = 0.5 * self.scenario.numerics.neighbour_skin * self.radii.l0;
        let c = &self.candidates;
        let stale = c.ref_pos.len() != nf
            || half_skin == 0.0
            || self.particles.pos[..nf]
                .par_iter()
                .zip(&c.ref_pos)
                .any(|(p, q)| (p - q).norm_squared() >= half_skin * half_skin);
        if stale {
            self.rebuild_neighbours();
        }
        let (near2, max2) = (self.radii.near().powi(2), self.radii.max().powi(2));
        let (cand, pos) = (&self.candidates.lists, &self.particles.pos);
        let fluid: Vec<u32> = (0..nf as u32).collect();
        let mut nl = cand.filtered(&fluid, pos, near2, max2);
        // Walls within reach of fluid get PPE rows and lists; all others stay P = 0.
        let reach = walls_in_lists(&nl, nf, &self.particles.kind);
        let walls: Vec<u32> = (nf..cand.len())
            .filter(|&s| reach[cand.query[s] as usize])
            .map(|s| s as u32)
            .collect();
        nl.append(cand.filtered(&walls, pos, near2, max2));
        self.slot_of.clear();
        self.slot_of.resize(self.particles.len(), NO_ROW);
        for (s, &i) in nl.query.iter().enumerate() {
            self.slot_of[i as usize] = s as u32;
        }
        self.nl = nl;
    }

    /// The cell search (public for benchmarks): re-sort the fluid by cell if `resort_every`
    /// steps have passed since the last sort, bin it, and list every pair within
    /// r_max + skin for the fluid and for the walls within that reach of fluid.
    pub fn rebuild_neighbours(&mut self) {
        let nf = self.particles.n_fluid();
        let every = self.scenario.numerics.resort_every;
        let mut fluid_bins = Bins::build(&self.grid, &self.particles.pos, 0..nf);
        let due = self
            .candidates
            .sorted_at
            .is_none_or(|s| self.steps >= s + every);
        if every > 0 && due {
            let perm = fluid_bins.sorted().to_vec();
            self.particles.permute_fluid(&perm);
            fluid_bins = Bins::build(&self.grid, &self.particles.pos, 0..nf);
            self.candidates.sorted_at = Some(self.steps);
        }
        let skin = self.scenario.numerics.neighbour_skin * self.radii.l0;
        let r2 = (self.radii.max() + skin).powi(2);
        let bins = [&fluid_bins, &self.solid_bins];
        let q: Vec<u32> = (0..nf as u32).collect();
        let pos = &self.particles.pos;
        let mut lists = NeighborLists::build(&self.grid, pos, &bins, q, r2, r2);
        let reach = walls_in_lists(&lists, nf, &self.particles.kind);
        let walls: Vec<u32> = (nf..self.particles.len())
            .filter(|&j| reach[j])
            .map(|j| j as u32)
            .collect();
        lists.append(NeighborLists::build(&self.grid, pos, &bins, walls, r2, r2));
        self.candidates.lists = lists;
        self.candidates.ref_pos = pos[..nf].to_vec();
        self.candidates.rebuilds += 1;
    }
}

/// Which particles are wall particles listed by one of the first `n_fluid` query slots.
fn walls_in_lists(nl: &NeighborLists, n_fluid: usize, kind: &[Kind]) -> Vec<bool> {
    let mut reach = vec![false; kind.len()];
    for q in 0..n_fluid {
        for &j in nl.all(q) {
            if kind[j as usize] == Kind::Wall {
                reach[j as usize] = true;
            }
        }
    }
    reach
}

/// Verlet candidate lists of [`Simulation::search_neighbours`].
#[derive(Debug, Default)]
pub(super) struct Candidates {
    /// Pairs within r_max + skin: fluid query slots 0..n_fluid, then walls.
    pub(super) lists: NeighborLists,
    /// Fluid positions at the cell search (empty: never built).
    pub(super) ref_pos: Vec<Vec3>,
    /// Step of the last re-sort of the fluid.
    pub(super) sorted_at: Option<u64>,
    /// Cell searches so far.
    pub(super) rebuilds: u64,
}
