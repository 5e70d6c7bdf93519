//! A boundary with a prescribed motion (docs/method.md §2.1): Stokes' first problem. A
//! plate under a resting layer of viscous liquid starts to slide at U along x; the liquid
//! above it follows as u(z, t) = U erfc(z / 2√(νt)) (Stokes 1851), here with the layer's
//! free top as a mirror (zero shear): u/U = Σₙ (−1)ⁿ [erfc((2nH + z)/δ) + erfc((2(n+1)H − z)/δ)],
//! δ = 2√(νt), z measured from the wall layer's centres, H the layer's height above them.

use nureru::particles::{Kind, Vec3};
use nureru::scenario::Scenario;

/// Plate speed [m/s].
const U: f64 = 0.01;

/// A 24 × 24 × 20 layer (l0 = 0.5 mm) of a liquid of ν = 1e-3 m²/s on a 32 × 32 plate of
/// three wall layers (they cover the Laplacian's 3.1 l0 below the first liquid layer; dummy
/// particles do not enter it) and one dummy layer, moving at U; no gravity, no surface
/// tension. 1,200 steps.
const SCENARIO: &str = r#"
name = "stokes-first-problem"
[numerics]
l0 = 5.0e-4
dt = 2.5e-5
end_time = 0.03
gravity = [0.0, 0.0, 0.0]

[fluid]
material = "syrup"

[materials.syrup]
density = 1000.0
viscosity = 1.0

[[geometry]]
type = "box"
min = [0.0, 0.0, 0.0]
max = [0.0115, 0.0115, 0.0095]

[[geometry]]
type = "plate"
center = [0.00575, 0.00575, -5.0e-4]
count = [32, 32]
wall_layers = 3
dummy_layers = 1
velocity = [0.01, 0.0, 0.0]

[output]
frame_interval = 0.01
"#;

/// erfc by Abramowitz & Stegun 7.1.26 (absolute error below 1.5e-7), extended to x < 0.
fn erfc(x: f64) -> f64 {
    let t = 1.0 / (1.0 + 0.327_591_1 * x.abs());
    let poly = t
        * (0.254_829_592
            + t * (-0.284_496_736
                + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
    let e = poly * (-x * x).exp();
    if x >= 0.0 { e } else { 2.0 - e }
}

/// u/U of Stokes' first problem in a layer of height `h` with a free top, at height `z`.
fn stokes(z: f64, h: f64, delta: f64) -> f64 {
    (0..20)
        .map(|n| {
            let n = n as f64;
            let sign = if n as i64 % 2 == 0 { 1.0 } else { -1.0 };
            sign * (erfc((2.0 * n * h + z) / delta) + erfc((2.0 * (n + 1.0) * h - z) / delta))
        })
        .sum()
}

/// The plate carries itself and the liquid: it has moved U t exactly, and at t = 0.03 s
/// (δ = 21.9 l0) the velocity of the liquid in the layer's centre column follows Stokes'
/// profile within 0.05 U at every layer. The rigid wall in the MPS Laplacian's wide stencil
/// acts as a no-slip plane about 0.9 l0 below the wall layer (measured: a deficit of about
/// 1.1 s/δ, 0.078 U at 0.01 s, 0.056 U at 0.02 s, 0.045 U at 0.03 s; docs/method.md §2.1).
#[test]
fn a_sliding_plate_drags_the_liquid_as_stokes_first_problem() {
    let sc = Scenario::from_toml(SCENARIO, "stokes").expect("valid scenario");
    let mut sim = nureru::run::simulation(&sc).expect("builds");
    assert!(sim.boundaries_move());
    let p = &sim.particles;
    let wall = |p: &nureru::particles::Particles| {
        (0..p.len())
            .filter(|&j| p.kind[j] == Kind::Wall)
            .map(|j| p.pos[j])
            .fold(Vec3::zeros(), |a, x| a + x)
            / p.count(Kind::Wall) as f64
    };
    let start = wall(p);
    let steps = sc.total_steps();
    for _ in 0..steps {
        sim.step().expect("stable");
    }
    let (t, l0) = (sim.time, sc.numerics.l0);
    let moved = wall(&sim.particles) - start;
    println!("plate moved {:?} m in {t} s", moved.as_slice());
    assert!((moved.x - U * t).abs() < 1e-12 && moved.yz().norm() < 1e-12);
    let nu = 1.0e-3;
    let delta = 2.0 * (nu * t).sqrt();
    // z from the wall layer (z = −l0); the free top half a spacing above the top layer.
    let (z_wall, h) = (-l0, 19.5 * l0 + l0);
    let (cx, cy) = (11.5 * l0 + moved.x, 11.5 * l0);
    let p = &sim.particles;
    let mut worst: f64 = 0.0;
    for layer in 0..20 {
        let z = layer as f64 * l0;
        let u: Vec<f64> = (0..p.n_fluid())
            .filter(|&i| {
                let x = p.pos[i];
                (x.z - z).abs() < 0.5 * l0
                    && (x.x - cx).abs() < 4.0 * l0
                    && (x.y - cy).abs() < 4.0 * l0
            })
            .map(|i| p.vel[i].x / U)
            .collect();
        assert!(u.len() > 30, "layer {layer}: {} particles", u.len());
        let mean = u.iter().sum::<f64>() / u.len() as f64;
        let exact = stokes(z - z_wall, h, delta);
        println!(
            "z = {layer:2} l0: u/U {mean:.4} (Stokes {exact:.4}, {} particles)",
            u.len()
        );
        worst = worst.max((mean - exact).abs());
    }
    println!("largest |u/U − Stokes| {worst:.4}");
    assert!(worst <= 0.05, "profile off by {worst:.4} U");
}

/// A small resting liquid block on a plate sliding at `velocity` for `steps` steps, with
/// `domain` as the `[domain]` table.
fn sliding(velocity: &str, steps: u32, domain: &str) -> Scenario {
    let text = format!(
        "name = \"sliding\"\n[numerics]\nl0 = 5.0e-4\ndt = 2.5e-5\nsteps = {steps}\n\
         gravity = [0.0, 0.0, 0.0]\n[fluid]\nmaterial = \"syrup\"\n[materials.syrup]\n\
         density = 1000.0\nviscosity = 1.0\n[[geometry]]\ntype = \"box\"\nmin = [0.0, 0.0, 0.0]\n\
         max = [0.003, 0.003, 0.002]\n[[geometry]]\ntype = \"plate\"\n\
         center = [0.0015, 0.0015, -5.0e-4]\ncount = [14, 14]\nvelocity = {velocity}\n\
         [domain]\n{domain}\n[output]\nframe_interval = 2.5e-4\n"
    );
    Scenario::from_toml(&text, "sliding.toml").expect("valid scenario")
}

/// [`sliding`] run into a fresh directory.
fn sliding_run(tag: &str, sc: Scenario) -> Result<nureru::run::RunOutcome, String> {
    let out = std::env::temp_dir().join(format!("nureru-sliding-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    nureru::run::run(sc, &nureru::run::RunOptions::quiet_into(out)).map_err(|e| e.to_string())
}

/// A moving plate is written with every frame (`frames/solid_NNNNNN.vtu`, listed in
/// run.pvd), at the position it has reached: frame k shows it moved by U t_k.
#[test]
fn frames_follow_a_moving_plate() {
    let sc = sliding("[0.2, 0.0, 0.0]", 30, "margin = 20.0");
    let r = sliding_run("frames", sc).expect("runs");
    assert!(r.ok(), "{:?}", r.summary.message);
    let read = |k: usize| {
        let f = r.dir.join(format!("frames/solid_{k:06}.vtu"));
        nureru::io::vtu::read_vtu(&f).expect("solid frame")
    };
    let mean_x = |k: usize| {
        let pts = read(k).points;
        pts.iter().map(|p| p[0]).sum::<f64>() / pts.len() as f64
    };
    // Frames at t = 0, 0.25, 0.5 and 0.75 ms (every 10 steps).
    for k in 1..4 {
        let moved = mean_x(k) - mean_x(0);
        let expect = 0.2 * 2.5e-4 * k as f64;
        assert!(
            (moved - expect).abs() < 1e-12,
            "frame {k}: {moved} m, expected {expect}"
        );
    }
    assert!(!r.dir.join("frames/solid.vtu").exists());
    let pvd = std::fs::read_to_string(r.dir.join("run.pvd")).expect("pvd");
    assert!(pvd.contains("frames/solid_000003.vtu"), "{pvd}");
    std::fs::remove_dir_all(&r.dir).ok();
}

/// A plate the scenario drives out of its explicit domain is refused before the run,
/// naming the velocity; a simulation stepped past the scenario's end stops when the plate
/// would leave, with the diagnosis and the state of the start of that step.
#[test]
fn a_plate_leaving_the_domain_is_refused_or_stops_the_step() {
    let domain = "min = [-0.004, -0.004, -0.004]\nmax = [0.008, 0.008, 0.006]";
    let e = sliding_run("leave", sliding("[2.0, 0.0, 0.0]", 200, domain)).expect_err("refused");
    assert!(
        e.contains("geometry[1].velocity") && e.contains("leaves the domain"),
        "{e}"
    );
    let sc = sliding("[2.0, 0.0, 0.0]", 60, domain);
    let mut sim = nureru::run::simulation(&sc).expect("builds: 60 steps stay inside");
    let p = &sim.particles;
    let far = p.pos[p.n_fluid()..]
        .iter()
        .map(|x| x.x)
        .fold(f64::MIN, f64::max);
    // The first step that would carry the far edge past x = 8 mm.
    let expect = ((8.0e-3 - far) / (2.0 * 2.5e-5)).floor() as u64 + 1;
    let err = loop {
        let before = sim.particles.pos.clone();
        match sim.step() {
            Ok(_) => assert!(sim.steps < 100, "never stopped"),
            Err(e) => {
                assert_eq!(sim.particles.pos, before, "state not restored");
                break e;
            }
        }
    };
    println!("{err}");
    match err {
        nureru::step::SimError::BoundaryLeft { step, .. } => {
            assert!(
                step.abs_diff(expect) <= 1,
                "stopped at step {step}, expected {expect}"
            )
        }
        e => panic!("{e}"),
    }
}

/// A velocity that is not a finite vector is refused at load, naming the key.
#[test]
fn a_non_finite_plate_velocity_names_the_key() {
    let text = SCENARIO.replace("velocity = [0.01, 0.0, 0.0]", "velocity = [inf, 0.0, 0.0]");
    let e = Scenario::from_toml(&text, "stokes").expect_err("refused");
    assert_eq!(e.key(), Some("geometry[1].velocity"), "{e}");
}
