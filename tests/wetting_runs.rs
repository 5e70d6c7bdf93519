//! Wetting runs at coarse resolution (docs/method.md §13, §11.6): the Laplace pressure of a
//! free drop and the equilibrium contact angles of the `natsume` model.

use nureru::calibrate::{free_drop, reference_scenario};
use nureru::run::{self, RunOptions, summary::Summary};
use nureru::scenario::{Scenario, builtin};

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("nureru-wet-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Equilibrium θ/2 angle of a scenario run to its equilibrium stop, its Young angle and the
/// run's summary.
fn equilibrium_angle(sc: Scenario, tag: &str) -> (f64, f64, Summary) {
    let young = sc
        .resolve_wetting()
        .unwrap()
        .unwrap()
        .young_angle_deg
        .unwrap();
    let opts = RunOptions::quiet_into(temp_dir(tag));
    let out = run::run(sc, &opts).expect("run starts");
    assert!(out.ok(), "{tag}: {:?}", out.summary.message);
    let _ = std::fs::remove_dir_all(&out.dir);
    let theta = out.summary.measurements["contact_angle_half_deg"];
    (theta, young, out.summary)
}

/// The built-in coarse scenario `name` settles within ±8° of its Young angle.
fn settles_near_young(name: &str) -> Summary {
    settles_near_young_with(name, &[])
}

/// The same with `--set` overrides (`key=value`, as on the command line).
fn settles_near_young_with(name: &str, set: &[&str]) -> Summary {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    let sc = builtin::load(name, &set).expect("built-in scenario");
    let (theta, young, summary) = equilibrium_angle(sc, name);
    println!("{name}: θ/2 = {theta:.1}°, Young {young:.1}°");
    assert!(
        (theta - young).abs() <= 8.0,
        "θ = {theta:.1}°, Young {young:.1}°"
    );
    summary
}

/// Glass: the angle, and the energy budget of the drop (run::energy): viscosity only
/// removes energy, so the drop never holds more kinetic energy than its surfaces and gravity
/// can release going from the hemisphere to the Young cap (measured 0.44×).
#[test]
fn glass_coarse_reaches_its_young_angle() {
    let s = settles_near_young("glass-coarse");
    let e = s.energy_budget.expect("a drop on a plate has a budget");
    println!("glass-coarse: {e:?}");
    assert!(
        e.kinetic_peak_ratio <= 1.0,
        "peak kinetic energy {:.3e} J at t = {:.2e} s is {:.2}× the {:.3e} J the drop can release",
        e.kinetic_peak_j,
        e.kinetic_peak_time_s,
        e.kinetic_peak_ratio,
        e.release_bound_j
    );
}

/// With eq. (37) along n^in on the targets (its first line, `eq37_direction = "normal"`, off
/// by default) the nylon drop reaches Young's angle (measured 66.5°, Young 71.8°), where the
/// default reading holds it at 36.5° (docs/natsume.md).
#[test]
fn nylon_coarse_reaches_its_young_angle_with_eq37_along_the_normal() {
    let _ = settles_near_young_with("nylon-coarse", &["wetting.eq37_direction=normal"]);
}

/// docs/method.md §11.6, first half: a free drop of R = 10 l0 without gravity shows 2γ/R in
/// its core (±10 %) with the calibration on (lattice sphere × relaxed drop, docs/method.md §11.6).
#[test]
fn free_drop_shows_the_laplace_pressure() {
    let sc = reference_scenario(10.0, 2000, &[]).unwrap();
    let d = free_drop(sc, 500, 0, false).expect("stable");
    println!(
        "core pressure {:.1} Pa vs 2γ/R = {:.1} Pa; surface radius {:.2}..{:.2} l0 (spread {:.2} %); \
         speed {:.3} m/s rms, {:.3} m/s max",
        d.core_pressure,
        d.laplace,
        d.radius_range_l0.0,
        d.radius_range_l0.1,
        100.0 * d.radius_spread,
        d.speed_rms_max.0,
        d.speed_rms_max.1
    );
    assert!(
        (d.core_pressure / d.laplace - 1.0).abs() <= 0.10,
        "core pressure {:.1} Pa vs {:.1} Pa",
        d.core_pressure,
        d.laplace
    );
}

/// The projection alone makes no flow: a free lattice drop without surface tension or
/// gravity stays exactly at rest with zero pressure, so the spurious currents of the drop
/// with surface tension come from how the surface force enters the step.
#[test]
fn free_drop_without_forces_stays_at_rest() {
    let set = ["wetting.model=\"none\"".to_string()];
    let sc = reference_scenario(10.0, 200, &set).unwrap();
    let d = free_drop(sc, 100, 50, false).expect("stable");
    assert!(
        d.speed_rms_max.1 < 1e-12,
        "speed {:e} m/s",
        d.speed_rms_max.1
    );
    assert!(
        d.core_pressure.abs() < 1e-9,
        "core {:e} Pa",
        d.core_pressure
    );
    let (lo, hi) = d.radius_range_l0;
    assert!(lo > 8.5 && hi < 10.0, "surface radius {lo:.2}..{hi:.2} l0");
    // The series (`nureru calibrate --every 50`): at rest and, by the cubic symmetry of the
    // lattice sphere, with an isotropic inertia tensor at every sample; the last sample is
    // the final state.
    let steps: Vec<u64> = d.series.iter().map(|s| s.step).collect();
    assert_eq!(steps, [50, 100, 150, 200]);
    for s in &d.series {
        assert!(
            s.speed_rms_max.1 < 1e-12,
            "step {}: {:e} m/s",
            s.step,
            s.speed_rms_max.1
        );
        assert!(
            (s.anisotropy - 1.0).abs() < 1e-9,
            "step {}: {}",
            s.step,
            s.anisotropy
        );
    }
    assert_eq!(d.series[3].radius_spread, d.radius_spread);
}

/// The Kondo drop given 30° on glass-coarse: C_sl pulls near-wall particles down, and a
/// fluid–wall collision distance below the wall's hollows (0.8 l0 lets a particle sink to
/// √(0.8² − ½) = 0.37 l0 above the top layer) let one through the plate until the run blew
/// up at step 1,117. With `pressure.wall_collision_distance` = 0.9 l0 no particle comes
/// closer to the top wall layer than √(0.9² − ½) = 0.56 l0 less what one pressure
/// correction moves it (asserted: ≥ 0.5 l0 over 1,500 steps; measured 0.558 l0).
#[test]
fn a_hydrophilic_kondo_drop_stays_above_the_wall() {
    use nureru::particles::Kind;
    let set = [
        "wetting.model=\"kondo\"".into(),
        "wetting.contact_angle_deg=30.0".into(),
    ];
    let sc = builtin::load("glass-coarse", &set).unwrap();
    let mut sim = nureru::run::simulation(&sc).unwrap();
    let p = &sim.particles;
    let top = (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Wall)
        .map(|i| p.pos[i].z)
        .fold(f64::NEG_INFINITY, f64::max);
    let l0 = sim.radii.l0;
    let mut lowest = f64::INFINITY;
    for step in 0..1500 {
        if let Err(e) = sim.step() {
            panic!("step {step}: {e}");
        }
        let p = &sim.particles;
        let z = (0..p.n_fluid())
            .map(|i| p.pos[i].z)
            .fold(f64::INFINITY, f64::min);
        lowest = lowest.min((z - top) / l0);
    }
    println!(
        "kondo 30° on glass-coarse: lowest fluid particle {lowest:.3} l0 above the top wall layer"
    );
    assert!(
        lowest >= 0.5,
        "a fluid particle came within {lowest:.3} l0 of the top wall layer"
    );
}

/// The Kondo drop given 60° on glass-coarse settles within ±8° of it once the Tanaka–Masunaga
/// density term is left out of the rows next to the free surface
/// (`pressure.gamma_tm_near_surface = false`; measured θ/2 57.6°). Their number density falls
/// short of n0 because the surface truncates their neighbourhood, and with the term (the
/// default, docs/method.md §6 as written) that deficit pulls the surface layer in and the same drop
/// settles at 73.6°.
#[test]
fn kondo_drop_without_the_surface_density_term_holds_its_angle() {
    let set = [
        "wetting.model=\"kondo\"".into(),
        "wetting.contact_angle_deg=60.0".into(),
        "pressure.gamma_tm_near_surface=false".into(),
    ];
    let sc = builtin::load("glass-coarse", &set).unwrap();
    let opts = RunOptions::quiet_into(temp_dir("kondo-60-surface"));
    let out = run::run(sc, &opts).expect("run starts");
    assert!(out.ok(), "{:?}", out.summary.message);
    let _ = std::fs::remove_dir_all(&out.dir);
    let theta = out.summary.measurements["contact_angle_half_deg"];
    println!("kondo 60° without the surface density term: θ/2 = {theta:.1}°");
    assert!((theta - 60.0).abs() <= 8.0, "θ/2 = {theta:.1}°");
}
