//! The built components a simulation starts from, and the settings the time step reads:
//! the step is handed these, never a scenario.

use crate::kernel::Radii;
use crate::models::SurfaceForce;
use crate::particles::{Kind, Liquid, Vec3};
use crate::pressure::settings::PressureParams;

/// What the time step reads besides its particles and models: built once from a scenario
/// (`nureru::run::simulation`), never the scenario itself.
#[derive(Debug, Clone)]
pub struct StepSettings {
    /// Time step dt [s].
    pub dt: f64,
    /// Gravity [m/s²].
    pub gravity: Vec3,
    /// The pressure step: PPE or projection, solver, free-surface test, collisions.
    pub pressure: PressureParams,
    /// Verlet skin of the neighbour lists [l0] (0 = cell search every step).
    pub neighbour_skin: f64,
    /// Re-sort the fluid by cell at a rebuild once this many steps have passed (0 = never).
    pub resort_every: u64,
    /// A velocity above `blowup_courant · l0 / dt` marks the run as diverged.
    pub blowup_courant: f64,
}

/// The built components a simulation starts from.
pub struct Setup {
    /// Initial fluid positions.
    pub fluid: Vec<Vec3>,
    /// Initial solid positions with their kind (wall or dummy).
    pub solid: Vec<(Vec3, Kind)>,
    /// Prescribed velocity of each solid particle [m/s] (same order as `solid`; empty: every
    /// solid at rest). A solid with a velocity translates with it (docs/method.md §2.1).
    pub solid_velocity: Vec<Vec3>,
    /// Lower and upper corner of the domain: fluid particles leaving it are removed.
    pub domain: (Vec3, Vec3),
    /// Radii and lattice constants.
    pub radii: Radii,
    /// Liquid properties.
    pub liquid: Liquid,
    /// Step settings.
    pub settings: StepSettings,
    /// Surface-tension stage models (built for the particles' persistent ids).
    pub forces: Vec<Box<dyn SurfaceForce>>,
}
