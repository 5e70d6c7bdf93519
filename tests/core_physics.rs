//! Still fluid, determinism across thread counts, and divergence handling (issue 2).

use nureru::run::{self, RunOptions};
use nureru::scenario::Scenario;
use nureru::step::Simulation;
use std::sync::Mutex;

/// Serialises the tests that use `run::run` (one of them sets the global Ctrl-C flag).
static RUNS: Mutex<()> = Mutex::new(());

/// A 10 x 10 x 10 water box in an open tank; `gravity` and `dt` set by the caller.
fn tank_scenario(gravity: f64, dt: f64, steps: u64) -> Scenario {
    let text = format!(
        r#"
name = "test-tank"
[numerics]
l0 = 1.0e-3
dt = {dt:e}
steps = {steps}
gravity = [0.0, 0.0, {gravity:e}]
[fluid]
material = "water"
[[geometry]]
type = "box"
min = [0.0, 0.0, 0.0]
max = [0.009, 0.009, 0.009]
[[geometry]]
type = "tank"
min = [0.0, 0.0, 0.0]
max = [0.009, 0.009, 0.014]
"#
    );
    Scenario::from_toml(&text, "test-tank").expect("valid scenario")
}

#[test]
fn still_box_without_gravity_stays_still() {
    let sc = tank_scenario(0.0, 1e-4, 200);
    let mut sim = nureru::run::simulation(&sc).expect("geometry");
    let nf = sim.particles.n_fluid();
    let interior_mean = |sim: &Simulation| {
        let v: Vec<f64> = (0..sim.particles.n_fluid())
            .filter(|&i| !sim.free_surface[i])
            .map(|i| sim.number_density[i])
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    sim.step().expect("step");
    let n_first = interior_mean(&sim);
    for _ in 1..200 {
        sim.step().expect("step");
    }
    let umax = sim.max_speed();
    let n_last = interior_mean(&sim);
    println!("max |u| = {umax:e} m/s, interior n/n0 {n_first} -> {n_last}");
    assert!(umax < 1e-6, "max |u| = {umax} m/s");
    assert_eq!(sim.particles.n_fluid(), nf);
    assert!((n_last / n_first - 1.0).abs() < 0.01);
    assert!((n_first - 1.0).abs() < 0.01, "interior n/n0 = {n_first}");
}

/// The kinetic energy each stage adds (`StepStats::kinetic_gain_j`) sums to the step's change
/// of kinetic energy, and in a tank under gravity the predictor's gain is what the pressure
/// correction takes back: hydrostatic balance is the projection's work.
#[test]
fn stage_energy_gains_add_up_to_the_kinetic_energy_change() {
    let sc = tank_scenario(-9.81, 1e-4, 100);
    let mut sim = nureru::run::simulation(&sc).expect("geometry");
    let ke0 = sim.kinetic_energy();
    let mut gain = [0.0f64; 3];
    for _ in 0..100 {
        let st = sim.step().expect("step");
        assert_eq!(st.removed, 0);
        for (g, d) in gain.iter_mut().zip(st.kinetic_gain_j) {
            *g += d;
        }
    }
    let change = sim.kinetic_energy() - ke0;
    let total: f64 = gain.iter().sum();
    println!("gains {gain:?} J, sum {total:e} J, kinetic energy change {change:e} J");
    assert!(
        (total - change).abs() <= 1e-9 * gain[0].abs(),
        "stages {total:e} J vs change {change:e} J"
    );
    assert!(gain[0] > 0.0 && gain[2] < 0.0, "{gain:?}");
    assert!(
        change.abs() < 0.01 * gain[0],
        "the box should stay near rest: change {change:e} J, predictor {:e} J",
        gain[0]
    );
}

/// Positions and pressures (by persistent id) after `steps` steps on a pool of `threads`.
fn state_after(threads: usize, steps: u64) -> Vec<(u32, [u64; 4])> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool");
    pool.install(|| {
        let mut sim =
            nureru::run::simulation(&tank_scenario(-9.81, 1e-4, steps)).expect("geometry");
        for _ in 0..steps {
            sim.step().expect("step");
        }
        let p = &sim.particles;
        let mut out: Vec<(u32, [u64; 4])> = (0..p.n_fluid())
            .map(|i| {
                let x = p.pos[i];
                (
                    p.id[i],
                    [
                        x.x.to_bits(),
                        x.y.to_bits(),
                        x.z.to_bits(),
                        p.press[i].to_bits(),
                    ],
                )
            })
            .collect();
        out.sort();
        out
    })
}

#[test]
fn bit_identical_for_one_and_two_threads() {
    let a = state_after(1, 60);
    let b = state_after(2, 60);
    assert_eq!(a.len(), b.len());
    let differing = a.iter().zip(&b).filter(|(x, y)| x != y).count();
    assert_eq!(
        differing, 0,
        "{differing} particles differ between 1 and 2 threads"
    );
    // The run did something: pressures are not all zero.
    assert!(a.iter().any(|(_, s)| f64::from_bits(s[3]) > 1.0));
}

#[test]
fn diverging_run_reports_and_keeps_last_good_frame() {
    let _guard = RUNS.lock().unwrap_or_else(|e| e.into_inner());
    // dt 50x too large for the falling column: velocities pass l0/dt within a few steps.
    let sc = tank_scenario(-9.81, 5e-3, 400);
    let dir = std::env::temp_dir().join(format!("nureru-diverge-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let opts = RunOptions {
        out: Some(dir.clone()),
        runs_dir: std::env::temp_dir(),
        force: true,
        allow_unstable_dt: true,
        quiet: true,
        ..Default::default()
    };
    // Without the override the dt is refused, naming the Courant limit.
    let refused = run::run(
        sc.clone(),
        &RunOptions {
            allow_unstable_dt: false,
            ..opts.clone()
        },
    );
    let msg = refused.expect_err("unstable dt refused").to_string();
    assert!(msg.contains("Courant"), "{msg}");
    let out = run::run(sc, &opts).expect("run starts");
    assert_eq!(out.summary.status, "diverged");
    assert!(!out.ok());
    assert!(out.summary.steps < 400);
    let m = out.summary.message.clone().unwrap_or_default();
    assert!(m.contains("step") && m.contains("particle id"), "{m}");
    let summary = std::fs::read_to_string(dir.join("summary.json")).expect("summary");
    assert!(summary.contains("\"status\": \"diverged\""));
    // The last frame holds the last good (finite) state.
    let mut frames: Vec<_> = std::fs::read_dir(dir.join("frames"))
        .expect("frames")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.to_string_lossy().contains("fluid_"))
        .collect();
    frames.sort();
    let last = nureru::io::vtu::read_vtu(frames.last().expect("a frame")).expect("readable");
    assert_eq!(last.points.len(), 1000);
    assert!(last.points.iter().flatten().all(|c| c.is_finite()));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fluid_leaving_the_domain_is_removed_and_counted() {
    // A 4 x 4 x 4 drop falling freely next to a small plate (no wall under it), with the
    // domain ending 5 l0 below: every particle falls out, is removed and counted.
    let text = r#"
name = "test-escape"
[numerics]
l0 = 1.0e-3
dt = 1.0e-4
steps = 600
[fluid]
material = "water"
[[geometry]]
type = "box"
min = [0.0, 0.0, 0.0]
max = [0.003, 0.003, 0.003]
[[geometry]]
type = "plate"
center = [0.02, 0.0, 0.0]
count = [4, 4]
[domain]
min = [-0.005, -0.005, -0.005]
max = [0.03, 0.01, 0.01]
"#;
    let sc = Scenario::from_toml(text, "test-escape").expect("valid");
    let mut sim = nureru::run::simulation(&sc).expect("geometry");
    assert_eq!(sim.particles.n_fluid(), 64);
    let mut ended = None;
    for _ in 0..600 {
        if let Err(e) = sim.step() {
            ended = Some(e.to_string());
            break;
        }
    }
    // The top layer (z = 3 mm) falls freely to the domain floor (z = -5 mm) in
    // sqrt(2 * 0.008 / 9.81) = 40.4 ms = 404 steps.
    assert_eq!(sim.removed, 64, "removed {}", sim.removed);
    assert!(
        (395..=415).contains(&sim.steps),
        "left after {} steps",
        sim.steps
    );
    let msg = ended.expect("run ends when no fluid is left");
    assert!(msg.contains("no fluid"), "{msg}");
}

#[test]
fn interrupted_run_writes_its_summary() {
    let _guard = RUNS.lock().unwrap_or_else(|e| e.into_inner());
    let sc = tank_scenario(-9.81, 1e-4, 50);
    let dir = std::env::temp_dir().join(format!("nureru-interrupt-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let opts = RunOptions {
        out: Some(dir.clone()),
        runs_dir: std::env::temp_dir(),
        quiet: true,
        ..Default::default()
    };
    run::INTERRUPTED.store(true, std::sync::atomic::Ordering::SeqCst);
    let out = run::run(sc, &opts);
    run::INTERRUPTED.store(false, std::sync::atomic::Ordering::SeqCst);
    let out = out.expect("run");
    assert_eq!(out.summary.status, "interrupted");
    assert_eq!(out.summary.steps, 0);
    assert!(dir.join("summary.json").is_file() && dir.join("run.pvd").is_file());
    let _ = std::fs::remove_dir_all(&dir);
}
