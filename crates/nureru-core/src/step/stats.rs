//! Step outcome types: errors, per-step figures, and the PPE benchmark hand-over.

/// Why a step failed.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// NaN or exploding velocity; the state was restored to the start of the step.
    #[error("diverged at step {step} (t = {time:.6e} s): particle id {particle} {reason}")]
    Diverged {
        /// Step that failed.
        step: u64,
        /// Simulated time at its start.
        time: f64,
        /// Persistent id of the first offending particle.
        particle: u32,
        /// What was wrong.
        reason: String,
    },
    /// A moving boundary (a solid with a prescribed velocity) reached the domain's edge.
    #[error(
        "a moving boundary left the domain at step {step} (t = {time:.6e} s): solid particle id {particle} would leave it; enlarge [domain] or shorten the run"
    )]
    BoundaryLeft {
        /// Step that would have moved it out.
        step: u64,
        /// Simulated time at its start.
        time: f64,
        /// Persistent id of the first solid particle outside.
        particle: u32,
    },
    /// Every fluid particle has left the domain.
    #[error("no fluid particle left in the domain at step {0}")]
    NoFluid(u64),
    /// An interruption ([`crate::interrupt`]) was requested during the step's neighbour
    /// search; the state is that of the start of the step (the fluid maybe re-sorted).
    #[error("interrupted during the neighbour search of step {}", .0 + 1)]
    Interrupted(u64),
}

/// Timings [ms] and solver figures of the last step.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepStats {
    /// Neighbour search (incl. re-sort).
    pub neighbours_ms: f64,
    /// Explicit terms: number density, surface forces, viscosity, predictor, free surface.
    pub explicit_ms: f64,
    /// The part of `explicit_ms` spent in the surface-tension / wetting model.
    pub surface_ms: f64,
    /// PPE assembly (divergence, rows, matrix).
    pub assembly_ms: f64,
    /// PPE solve.
    pub solve_ms: f64,
    /// Pressure correction and diagnostics.
    pub correction_ms: f64,
    /// PCG iterations.
    pub ppe_iterations: u32,
    /// Final PCG relative residual.
    pub ppe_residual: f64,
    /// PPE unknowns.
    pub ppe_rows: usize,
    /// Non-zeros of the PPE matrix.
    pub ppe_nnz: usize,
    /// Dirichlet (free-surface) particles.
    pub dirichlet: usize,
    /// Fluid particles removed for leaving the domain in this step.
    pub removed: usize,
    /// Whether the neighbour lists needed a cell search this step (Verlet skin exceeded).
    pub neighbour_rebuild: bool,
    /// Work [J] of the surface force over the step on (wetting targets, every other liquid
    /// particle): its power on the flow, m a·u dt at the velocity of the step's start (which
    /// the projection made divergence-free). Not the kinetic energy the predictor alone
    /// adds: most of a surface force is a gradient that the projection removes again.
    pub surface_work_j: (f64, f64),
    /// Kinetic energy [J] the step's stages added to the liquid: the explicit predictor
    /// (viscosity, gravity, surface force, pinning), the collisions, the pressure
    /// correction. Their sum is the step's change of kinetic energy (less what removed
    /// particles carried); which stage feeds a spurious current shows here.
    pub kinetic_gain_j: [f64; 3],
}

impl StepStats {
    /// The pressure solve's iterations, residual and row count.
    pub fn record_solve(&mut self, info: &crate::pressure::pcg::SolveInfo, rows: usize) {
        self.ppe_iterations = info.iterations;
        self.ppe_residual = info.residual;
        self.ppe_rows = rows;
    }

    /// Total wall time of the step [ms].
    pub fn total_ms(&self) -> f64 {
        self.neighbours_ms
            + self.explicit_ms
            + self.assembly_ms
            + self.solve_ms
            + self.correction_ms
    }
}

/// Inputs of the PPE assembly (see [`super::Simulation::prepare_ppe`]).
pub struct PpeInputs {
    pub(super) n_k: Vec<f64>,
    pub(super) dirichlet: Vec<bool>,
}

/// A pressure system `A x = b` with its warm-start guess.
pub struct PpeSystem {
    /// Matrix.
    pub a: crate::pressure::csr::Csr,
    /// Right-hand side.
    pub b: Vec<f64>,
    /// Warm start (pressures of the previous step).
    pub x0: Vec<f64>,
}

/// Heap memory of a simulation's largest parts [bytes] (capacities at the time of the call).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MemoryUse {
    /// Particle state (positions, velocities, pressures, kinds, ids) and the per-particle
    /// fields and index maps of a step.
    pub particles: usize,
    /// The exact neighbour lists of the step.
    pub neighbour_lists: usize,
    /// The Verlet candidate lists (with skin) and their reference positions.
    pub verlet_candidates: usize,
    /// The walls' solid neighbours (listed once) and the solid bins.
    pub wall_lists: usize,
    /// The last step's PPE matrix (12 bytes per stored entry, 4 per row; the default core:
    /// the consistent projection's operator is not counted), rebuilt every step.
    pub ppe_matrix: usize,
}

impl MemoryUse {
    /// Sum of the parts.
    pub fn total(&self) -> usize {
        self.particles
            + self.neighbour_lists
            + self.verlet_candidates
            + self.wall_lists
            + self.ppe_matrix
    }
}

impl super::Simulation {
    /// The heap memory of the simulation's largest parts.
    pub fn memory_use(&self) -> MemoryUse {
        use std::mem::size_of;
        let p = &self.particles;
        let v3 = size_of::<crate::particles::Vec3>();
        let state = (2 * v3 + 8 + 1 + 4) * p.pos.len();
        let fields = 8 * self.number_density.capacity()
            + self.free_surface.capacity()
            + self.pressure_kind.capacity()
            + 4 * (self.slot_of.capacity() + self.row_of.capacity())
            + v3 * self.solid_normal.capacity();
        let c = &self.candidates;
        MemoryUse {
            particles: state + fields,
            neighbour_lists: self.nl.heap_bytes(),
            verlet_candidates: c.lists.heap_bytes() + v3 * c.ref_pos.capacity(),
            wall_lists: c.solid.heap_bytes() + self.solid_bins.heap_bytes(),
            ppe_matrix: match self.stats.ppe_nnz {
                0 => 0,
                nnz => 12 * nnz + 4 * (self.stats.ppe_rows + 1),
            },
        }
    }
}
