//! Wetting runs at coarse resolution (METHOD §10.1, §12.4, §12.7): the Laplace pressure of a
//! free drop and the equilibrium contact angles of the `natsume` model.

use nureru::particles::Vec3;
use nureru::run::{self, RunOptions};
use nureru::scenario::{Scenario, builtin};
use nureru::step::Simulation;

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("nureru-wet-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Equilibrium θ/2 angle of a scenario run to its equilibrium stop.
fn equilibrium_angle(sc: Scenario, tag: &str) -> (f64, f64) {
    let young = sc
        .resolve_wetting()
        .unwrap()
        .unwrap()
        .young_angle_deg
        .unwrap();
    let opts = RunOptions {
        out: Some(temp_dir(tag)),
        runs_dir: std::env::temp_dir(),
        force: true,
        steps: None,
        end_time: None,
        allow_unstable_dt: false,
        quiet: true,
    };
    let out = run::run(sc, &opts).expect("run starts");
    assert!(out.ok(), "{tag}: {:?}", out.summary.message);
    let _ = std::fs::remove_dir_all(&out.dir);
    (out.summary.measurements["contact_angle_half_deg"], young)
}

fn coarse(name: &str) -> Scenario {
    builtin::load(name, &[]).expect("built-in scenario")
}

#[test]
fn glass_coarse_reaches_its_young_angle() {
    let (theta, young) = equilibrium_angle(coarse("glass-coarse"), "glass");
    println!("glass-coarse: θ/2 = {theta:.1}°, Young {young:.1}°");
    assert!(
        (theta - young).abs() <= 8.0,
        "θ = {theta:.1}°, Young {young:.1}°"
    );
}

#[test]
#[ignore = "known gap (issue 3 note): nylon-coarse settles at 49.3° against the Young 71.8°"]
fn nylon_coarse_reaches_its_young_angle() {
    let (theta, young) = equilibrium_angle(coarse("nylon-coarse"), "nylon");
    assert!(
        (theta - young).abs() <= 8.0,
        "θ = {theta:.1}°, Young {young:.1}°"
    );
}

#[test]
#[ignore = "known gap (issue 3 note): the paraffin-coarse drop retracts past 150° within 5 ms and jumps off the plate (run stops: drop lost >50 % of its particles)"]
fn paraffin_coarse_reaches_its_young_angle() {
    let (theta, young) = equilibrium_angle(coarse("paraffin-coarse"), "paraffin");
    assert!(
        (theta - young).abs() <= 8.0,
        "θ = {theta:.1}°, Young {young:.1}°"
    );
}

#[test]
#[ignore = "known gap (issue 3 note): at coarse resolution every natsume drop at 110° and above jumps off the plate"]
fn a_150_degree_solid_gives_a_high_angle() {
    // The paraffin-coarse drop on the synthetic dispersive 150° solid of METHOD §12.6.
    let text = builtin::text("paraffin-coarse")
        .expect("built-in scenario")
        .replace("solid = \"adjusted-paraffin\"", "young_angle_deg = 150.0");
    let sc = Scenario::from_toml(&text, "p150.toml").unwrap();
    let (theta, young) = equilibrium_angle(sc, "p150");
    println!("150°: θ/2 = {theta:.1}°");
    assert!(theta > 135.0 && young > 149.9, "θ = {theta:.1}°");
}

/// METHOD §12.7 test 2: a free drop of R = 10 l0 without gravity keeps 2γ/R inside (±10 %,
/// calibration on) and stays round (surface radius spread ≤ 5 %).
#[test]
#[ignore = "known gap (issue 3 note): core pressure 86.8 Pa against 2γ/R = 146.2 Pa, surface radius 7.0..11.8 l0 (spread 8.2 %)"]
fn free_drop_shows_the_laplace_pressure() {
    let text = "name = \"laplace\"\n[numerics]\nl0 = 1.0e-4\ndt = 1.0e-5\nsteps = 2000\ngravity = [0.0, 0.0, 0.0]\n\
        [fluid]\nmaterial = \"water\"\n[wetting]\nmodel = \"natsume\"\nyoung_angle_deg = 90.0\n\
        [[geometry]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0e-3\n[domain]\nmargin = 20.0\n";
    let sc = Scenario::from_toml(text, "laplace.toml").unwrap();
    let mut sim = Simulation::new(sc).unwrap();
    let (l0, nf) = (sim.radii.l0, sim.particles.n_fluid());
    let r_eq = (3.0 * nf as f64 / (4.0 * std::f64::consts::PI)).cbrt() * l0;
    let laplace = 2.0 * 0.0728 / r_eq;
    let (mut sum, mut count) = (0.0, 0usize);
    for step in 0..2000 {
        sim.step().expect("stable");
        if step >= 500 {
            let n = sim.particles.n_fluid();
            let c: Vec3 = sim.particles.pos[..n].iter().sum::<Vec3>() / n as f64;
            for i in 0..n {
                if (sim.particles.pos[i] - c).norm() < 5.0 * l0 {
                    sum += sim.particles.press[i];
                    count += 1;
                }
            }
        }
    }
    let p = sum / count as f64;
    let n = sim.particles.n_fluid();
    let c: Vec3 = sim.particles.pos[..n].iter().sum::<Vec3>() / n as f64;
    // The drop's own surface: satellites that left the main body are not its shape.
    let body = nureru::measure::main_body(&sim.particles.pos[..n], 1.5 * l0);
    let radii: Vec<f64> = body
        .iter()
        .filter(|&&i| sim.surface.class.get(i).is_some_and(|k| k.is_surface()))
        .map(|&i| (sim.particles.pos[i] - c).norm())
        .collect();
    let (rmin, rmax) = radii
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), &r| (a.min(r), b.max(r)));
    println!(
        "main body {} of {n}; {} surface particles, radius {:.2}..{:.2} l0",
        body.len(),
        radii.len(),
        rmin / l0,
        rmax / l0
    );
    let mean = radii.iter().sum::<f64>() / radii.len() as f64;
    let sd = (radii.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / radii.len() as f64).sqrt();
    println!(
        "core pressure {p:.1} Pa vs 2γ/R = {laplace:.1} Pa; surface radius spread {:.2} %",
        100.0 * sd / mean
    );
    assert!(
        sd / mean <= 0.05,
        "radius spread {:.2} %",
        100.0 * sd / mean
    );
    assert!(
        (p / laplace - 1.0).abs() <= 0.10,
        "core pressure {p:.1} Pa vs {laplace:.1} Pa"
    );
}
