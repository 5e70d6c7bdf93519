//! The consistent projection (`pressure.gradient_form = "consistent"`,
//! `src/pressure/projection.rs`): a free drop held by the `kondo` pair potential comes to
//! rest, which the default core's drop does not (docs/resting-drop.md).

use nureru::oscillation::spheroid_scenario;
use nureru::step::Simulation;

/// A spherical water drop of R = 10 l0 (1 mm) under the `kondo` potential, no gravity.
fn free_drop(core: &str, steps: u64) -> Simulation {
    let sets: Vec<String> = [
        "wetting.model=\"kondo\"".to_string(),
        format!("pressure.gradient_form=\"{core}\""),
        "pressure.clip_negative=false".to_string(),
        "pressure.tolerance=1e-3".to_string(),
    ]
    .into();
    let sc = spheroid_scenario(10.0, 1.0, steps, &sets).expect("scenario");
    nureru::run::simulation(&sc).expect("geometry")
}

/// rms speed of the liquid [m/s].
fn rms_speed(sim: &Simulation) -> f64 {
    let nf = sim.particles.n_fluid();
    let m = sim.liquid.density * sim.radii.l0.powi(3);
    (2.0 * sim.kinetic_energy() / (m * nf as f64)).sqrt()
}

/// After 2,000 steps (20 ms, 2.4 Rayleigh periods) the drop's rms speed is at most 3 % of the
/// capillary velocity √(γ/ρR) = 0.27 m/s (issue 24's requirement); the pressure solve
/// converges on every step, and once the drop has settled (the last 1,000 steps) in under
/// 30 Jacobi-CG iterations. Measured 2026-12-22: 6.7 mm/s, 13–15 iterations (127 on the
/// first steps from the lattice); the default core's drop keeps 0.29 m/s.
#[test]
fn a_free_kondo_drop_comes_to_rest_in_the_consistent_core() {
    let mut sim = free_drop("consistent", 2000);
    let v_cap = (sim.liquid.surface_tension / (sim.liquid.density * 1e-3)).sqrt();
    let mut worst_its = 0;
    for s in 0..2000 {
        sim.step().expect("stable");
        if s >= 1000 {
            worst_its = worst_its.max(sim.stats.ppe_iterations);
        }
        assert!(sim.stats.ppe_residual <= 1e-3, "PPE not converged");
    }
    let rms = rms_speed(&sim);
    assert!(
        rms <= 0.03 * v_cap,
        "rms {rms:.4} m/s against 3 % of {v_cap:.3} m/s"
    );
    assert!(worst_its < 30, "PPE took {worst_its} iterations");
}

/// The default (Laplacian) core keeps the same drop boiling: the comparison that makes the
/// first test meaningful: after 400 steps its rms speed is above half the capillary velocity
/// (measured 0.30 m/s, 1.1 √(γ/ρR)).
#[test]
fn the_default_core_keeps_the_same_drop_moving() {
    let mut sim = free_drop("difference", 400);
    let v_cap = (sim.liquid.surface_tension / (sim.liquid.density * 1e-3)).sqrt();
    for _ in 0..400 {
        sim.step().expect("stable");
    }
    let rms = rms_speed(&sim);
    assert!(rms > 0.5 * v_cap, "rms {rms:.4} m/s");
}
