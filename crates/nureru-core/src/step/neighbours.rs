//! Step 1 of docs/method.md §4: the neighbour lists (§3), filtered every step from Verlet
//! candidates that a cell search renews when a fluid particle has moved more than half the skin.
//!
//! A wall particle's solid neighbours never change: they are listed once, the first time
//! the wall comes within reach of the liquid, and only its liquid neighbours go through the
//! cell search and the filter (the solid part was a third of every cell search).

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
        let half_skin = 0.5 * self.settings.neighbour_skin * self.radii.l0;
        let c = &self.candidates;
        let stale = c.ref_pos.len() != nf
            || half_skin == 0.0
            || self.particles.pos[..nf]
                .par_iter()
                .zip(&c.ref_pos)
                .any(|(p, q)| (p - q).norm_squared() >= half_skin * half_skin)
            || c.solid_shift >= half_skin;
        if stale {
            self.rebuild_neighbours();
        }
        let (near2, max2) = (self.radii.near().powi(2), self.radii.max().powi(2));
        let (cand, pos) = (&self.candidates.lists, &self.particles.pos);
        let fluid: Vec<u32> = (0..nf as u32).collect();
        let mut nl = cand.filtered(&fluid, pos, near2, max2);
        // Walls within reach of fluid get PPE rows and lists; all others stay P = 0. A wall's
        // candidates are liquid only, so it is within reach iff one of them is within r_max
        // (the same squared distance the fluid's filter compares, so the same walls).
        let walls: Vec<u32> = (nf as u32..cand.len() as u32)
            .into_par_iter()
            .filter(|&s| {
                let w = pos[cand.query[s as usize] as usize];
                let near = |j: &u32| (pos[*j as usize] - w).norm_squared() < max2;
                cand.all(s as usize).iter().any(near)
            })
            .collect();
        let solid = &self.candidates.solid;
        let known = |i: u32| {
            let s = solid.slot[i as usize] as usize;
            (solid.lists.near(s), solid.lists.far(s))
        };
        nl.append(cand.filtered_with(&walls, pos, (near2, max2), known));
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
        let every = self.settings.resort_every;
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
        if self.moving {
            self.refresh_moving_solids();
        }
        let skin = self.settings.neighbour_skin * self.radii.l0;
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
        let (near2, max2) = (self.radii.near().powi(2), self.radii.max().powi(2));
        self.candidates.solid.add(
            &walls,
            &self.grid,
            pos,
            (&self.solid_bins, nf),
            (near2, max2),
        );
        // Walls' candidates: liquid only (their solid neighbours are in `solid`), the fluid
        // lists read backwards (the same pairs as a search from the walls, which cost a third
        // of every cell search).
        lists.append(lists.transposed(walls, pos.len()));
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
    /// Exact solid neighbours of the walls that have come within reach of the liquid.
    pub(super) solid: StaticLists,
    /// Largest distance a moving solid has travelled since the cell search [m].
    pub(super) solid_shift: f64,
}

/// The exact (near, far) solid neighbours of wall particles, listed once per wall.
#[derive(Debug, Default)]
pub(super) struct StaticLists {
    lists: NeighborLists,
    /// Slot of each particle in `lists` ([`NO_ROW`]: not listed yet).
    slot: Vec<u32>,
    /// Fluid count the indices refer to: removing fluid shifts every solid index.
    n_fluid: usize,
}

impl StaticLists {
    /// Heap bytes of the walls' static lists.
    pub(super) fn heap_bytes(&self) -> usize {
        self.lists.heap_bytes() + 4 * self.slot.capacity()
    }

    /// List the walls of `walls` not listed yet (solids are static, so once is enough).
    fn add(
        &mut self,
        walls: &[u32],
        grid: &crate::neighbors::CellGrid,
        pos: &[Vec3],
        (solid_bins, n_fluid): (&Bins, usize),
        radii2: (f64, f64),
    ) {
        if self.n_fluid != n_fluid || self.slot.len() != pos.len() {
            *self = Self {
                n_fluid,
                slot: vec![NO_ROW; pos.len()],
                ..Self::default()
            };
        }
        let new: Vec<u32> = walls
            .iter()
            .copied()
            .filter(|&w| self.slot[w as usize] == NO_ROW)
            .collect();
        if new.is_empty() {
            return;
        }
        let base = self.lists.len() as u32;
        for (k, &w) in new.iter().enumerate() {
            self.slot[w as usize] = base + k as u32;
        }
        let lists = NeighborLists::build(grid, pos, &[solid_bins], new, radii2.0, radii2.1);
        self.lists.append(lists);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every list (fluid and wall queries, near and all parts) holds exactly the particles a
    /// brute-force scan finds, after the drop has moved and the candidates were rebuilt, and
    /// again after fluid was removed (which shifts every solid index).
    #[test]
    fn lists_with_static_wall_parts_match_brute_force() {
        let mut sim = Simulation::new(drop_on_plate()).expect("build");
        for _ in 0..40 {
            sim.step().expect("step");
        }
        assert!(
            sim.candidates.rebuilds >= 2,
            "{} searches",
            sim.candidates.rebuilds
        );
        // The lists of a step are those of its start: filter them at the current positions.
        sim.search_neighbours();
        check_against_brute_force(&sim);
        // A few fluid particles leave the domain and are removed, as in a step.
        let nf = sim.particles.n_fluid();
        let outside = sim.domain.1 + Vec3::repeat(1.0);
        let leaving: Vec<usize> = (7..nf).step_by(200).collect();
        for &i in &leaving {
            sim.particles.pos[i] = outside;
        }
        assert_eq!(sim.remove_escaped(), leaving.len());
        sim.search_neighbours();
        check_against_brute_force(&sim);
    }

    /// A lattice hemisphere of radius 6.5 l0 (l0 = 0.15 mm) resting on a 30 × 30 plate of
    /// one wall and three dummy layers, under `kondo` with a prescribed 30°: it spreads, so
    /// the Verlet candidates must be rebuilt.
    fn drop_on_plate() -> crate::step::Setup {
        use crate::models::surface_tension::kondo2007::KondoForce;
        use crate::step::{Setup, StepSettings};
        let l0 = 1.5e-4;
        let at = |i: i32, j: i32, k: i32| Vec3::new(i as f64, j as f64, k as f64) * l0;
        let mut fluid = Vec::new();
        for k in 0..7 {
            for j in -7..=7 {
                for i in -7..=7 {
                    if ((i * i + j * j + k * k) as f64) < 6.5 * 6.5 {
                        fluid.push(at(i, j, k));
                    }
                }
            }
        }
        let mut solid = Vec::new();
        for k in 1..=4 {
            for j in -15..15 {
                for i in -15..15 {
                    let kind = if k == 1 { Kind::Wall } else { Kind::Dummy };
                    solid.push((at(i, j, -k), kind));
                }
            }
        }
        let radii = crate::kernel::Radii::new(l0, 2.1, 3.1, 2.1);
        let force = KondoForce::new(0.0728, 30.0, l0, 3.1 * l0);
        Setup {
            fluid,
            solid,
            domain: (at(-25, -25, -14), at(25, 25, 20)),
            radii,
            liquid: crate::particles::Liquid {
                density: 998.2,
                viscosity: 1.0e-3,
                surface_tension: 0.0728,
            },
            solid_velocity: Vec::new(),
            settings: StepSettings {
                dt: 1.5e-5,
                gravity: Vec3::new(0.0, 0.0, -9.81),
                pressure: Default::default(),
                neighbour_skin: 0.4,
                resort_every: 20,
                blowup_courant: 1.0,
            },
            forces: vec![Box::new(force)],
        }
    }

    fn check_against_brute_force(sim: &Simulation) {
        let (near2, max2) = (sim.radii.near().powi(2), sim.radii.max().powi(2));
        let pos = &sim.particles.pos;
        let walls = (0..sim.nl.len())
            .filter(|&s| sim.particles.kind[sim.nl.query[s] as usize] == Kind::Wall)
            .count();
        assert!(walls > 100, "only {walls} wall queries");
        for s in 0..sim.nl.len() {
            let i = sim.nl.query[s] as usize;
            let d2 = |j: usize| (pos[j] - pos[i]).norm_squared();
            let brute = |r2: f64| -> Vec<u32> {
                (0..pos.len())
                    .filter(|&j| j != i && d2(j) < r2)
                    .map(|j| j as u32)
                    .collect()
            };
            let sorted = |l: &[u32]| {
                let mut v = l.to_vec();
                v.sort_unstable();
                v
            };
            assert_eq!(sorted(sim.nl.near(s)), brute(near2), "near list of {i}");
            assert_eq!(sorted(sim.nl.all(s)), brute(max2), "list of {i}");
        }
    }
}
