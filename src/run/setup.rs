//! From a scenario to the built components of a simulation: the particles of its
//! `[[geometry]]`, the radii, the liquid, the step settings and the wetting model. The time
//! step itself never sees the scenario (`crate::step::Setup`).

use crate::geometry;
use crate::kernel::Radii;
use crate::particles::Vec3;
use crate::scenario::Scenario;
use crate::step::{Setup, Simulation, StepSettings};

/// The step settings of a validated scenario.
fn step_settings(sc: &Scenario) -> StepSettings {
    let n = &sc.numerics;
    StepSettings {
        dt: n.dt,
        gravity: Vec3::from(n.gravity),
        pressure: sc.pressure.clone(),
        neighbour_skin: n.neighbour_skin,
        resort_every: n.resort_every,
        blowup_courant: n.blowup_courant,
    }
}

/// Build the initial simulation of a validated scenario; errors name the scenario key.
pub fn simulation(sc: &Scenario) -> Result<Simulation, (String, String)> {
    let built = geometry::build(sc)?;
    let n = &sc.numerics;
    let radii = Radii::new(n.l0, n.re_grad, n.re_lap, n.re_nd);
    // The wetting model's per-particle tables are indexed by persistent id: fluid ids
    // first, then the solids in the order the geometry made them.
    let nf = built.fluid.len();
    let mut shape_of_id = vec![usize::MAX; nf + built.solid.len()];
    shape_of_id[nf..].copy_from_slice(&built.solid_shape);
    let forces = crate::scenario::wetting::surface_models(sc, &radii, &shape_of_id)?;
    crate::interrupt::check(shape_of_id.len(), "setting up the surface-force model")?;
    Simulation::new(Setup {
        fluid: built.fluid,
        solid: built.solid,
        solid_velocity: built.solid_velocity,
        domain: (built.domain_min, built.domain_max),
        radii,
        liquid: sc.liquid(),
        settings: step_settings(sc),
        forces,
    })
}
