//! The default wetting model `adhesion` (docs/wetting.md) on coarse drops (l0 = 0.15 mm,
//! R = 1 mm): Newton's third law between liquid and solid, the energy it implies never
//! growing, a plate of two materials wetted particle by particle, and angles that follow
//! the works of adhesion.

use nureru::measure::{contact_angle_half_deg, main_body};
use nureru::particles::{Kind, Vec3};
use nureru::scenario::{Scenario, builtin};
use nureru::step::Simulation;
use std::sync::OnceLock;

/// Simulated time of the settling runs [s]: the coarse drops stop moving by 0.1 s.
const SETTLE: f64 = 0.12;

/// A built-in scenario as it is.
fn drop_scenario(name: &str) -> Scenario {
    builtin::load(name, &[]).expect("built-in scenario")
}

/// Top wall-layer height of a simulation.
fn wall_top(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Wall)
        .map(|i| p.pos[i].z)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Run `sc` for `time` seconds.
fn settle(sc: Scenario, time: f64) -> Simulation {
    let mut sim = Simulation::new(sc).expect("builds");
    while sim.time < time - 1e-12 {
        if let Err(e) = sim.step() {
            panic!("step {}: {e}", sim.steps);
        }
    }
    sim
}

/// θ/2 angle (the runs' measurement, docs/method.md §13, on the largest connected body)
/// of the liquid particles `keep` selects.
fn half_angle(sim: &Simulation, keep: impl Fn(&Vec3) -> bool) -> f64 {
    let p = &sim.particles;
    let l0 = sim.radii.l0;
    let liquid: Vec<Vec3> = p.pos[..p.n_fluid()]
        .iter()
        .copied()
        .filter(|x| keep(x))
        .collect();
    // The drop without particles that left it, as the runs measure it.
    let body: Vec<Vec3> = main_body(&liquid, 1.5 * l0)
        .into_iter()
        .map(|i| liquid[i])
        .collect();
    println!(
        "  {} of {} liquid particles in the drop's body",
        body.len(),
        liquid.len()
    );
    contact_angle_half_deg(&body, wall_top(sim), l0).expect("a drop")
}

/// The settled θ/2 angle of a built-in single-drop scenario started from its hemisphere,
/// and its Young angle; each run once per test binary.
fn settled(name: &'static str) -> (f64, f64) {
    static RUNS: [OnceLock<(f64, f64)>; 2] = [const { OnceLock::new() }; 2];
    let slot = match name {
        "adhesion-glass-coarse" => 0,
        "adhesion-paraffin-coarse" => 1,
        _ => panic!("no slot for {name}"),
    };
    *RUNS[slot].get_or_init(|| {
        let sc = drop_scenario(name);
        let wetting = sc.resolve_wetting().ok().flatten();
        let young = wetting
            .and_then(|w| w.young_angle_deg)
            .expect("a Young angle");
        let theta = half_angle(&settle(sc, SETTLE), |_| true);
        println!("{name}: θ/2 {theta:.1}° (Young {young:.1}°)");
        (theta, young)
    })
}

/// Every liquid–solid pair force acts on both particles with opposite signs: the net
/// force the liquid gets through the model and the net reaction on the solid sum to zero
/// to round-off, on a drop that has moved off its lattice (200 steps).
#[test]
fn liquid_and_solid_forces_are_equal_and_opposite() {
    let mut sim = settle(drop_scenario("adhesion-glass-coarse"), 200.0 * 1.5e-5);
    sim.search_neighbours();
    let ctx = sim.surface_context();
    let nf = sim.particles.n_fluid();
    let mut acc = vec![Vec3::zeros(); nf];
    for f in &sim.forces {
        f.accumulate(&ctx, &mut acc);
    }
    let m = sim.liquid.density * sim.radii.l0.powi(3);
    let on_liquid: Vec3 = acc.iter().map(|a| a * m).sum();
    let scale: f64 = acc.iter().map(|a| a.norm() * m).sum();
    let reaction = sim.solid_reaction().expect("adhesion has pair forces");
    assert!(reaction[..nf].iter().all(|r| r.norm() == 0.0));
    let on_solid: Vec3 = reaction.iter().sum();
    println!("liquid {on_liquid:?} N, solid {on_solid:?} N, Σ|F| {scale:e} N");
    // The plate carries a real share of the forces, which the liquid's own pairs cannot
    // cancel (they do so exactly by antisymmetry).
    assert!(on_solid.norm() > 1e-3 * scale, "reaction {on_solid:?}");
    assert!(
        (on_liquid + on_solid).norm() <= 1e-12 * scale,
        "liquid {on_liquid:?} + solid {on_solid:?}"
    );
}

/// The model's forces only spend the energy it implies: kinetic + surface + gravitational
/// energy, read at every output frame (0.005 s) of a 0.06 s relaxation, never exceeds the
/// previous frame's by more than 0.5 % of the initial surface energy.
#[test]
fn total_energy_never_grows() {
    use nureru::run::{self, RunOptions};
    let sc = drop_scenario("adhesion-glass-coarse");
    let mut fresh = Simulation::new(sc.clone()).unwrap();
    fresh.search_neighbours();
    let s0 = fresh.surface_energy().expect("adhesion implies an energy");
    let dir = std::env::temp_dir().join(format!("nureru-adhesion-energy-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut sc = sc;
    sc.numerics.end_time = Some(0.06);
    sc.measure.equilibrium = false;
    let out = run::run(sc, &RunOptions::quiet_into(dir.clone())).expect("run starts");
    assert!(out.ok(), "{:?}", out.summary.message);
    let text = std::fs::read_to_string(out.dir.join("series.csv")).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).expect(name);
    let (t, e) = (col("time_s"), col("total_energy_j"));
    let rows: Vec<(f64, f64)> = lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (v[t], v[e])
        })
        .collect();
    let mut frames = vec![s0 + fresh.gravity_energy()];
    for k in 1..=12 {
        let at = k as f64 * 0.005;
        let row = rows
            .iter()
            .min_by(|a, b| (a.0 - at).abs().total_cmp(&(b.0 - at).abs()))
            .unwrap();
        frames.push(row.1);
    }
    println!("initial surface energy {s0:.4e} J; total at frames {frames:?}");
    assert!(s0 > 0.0);
    for (k, w) in frames.windows(2).enumerate() {
        assert!(
            w[1] - w[0] <= 0.005 * s0,
            "frame {k} → {}: total energy grew by {:.3e} J ({:.2} % of {s0:.3e} J)",
            k + 1,
            w[1] - w[0],
            100.0 * (w[1] - w[0]) / s0
        );
    }
}

/// Each solid particle wets by its own material: on a plate of glass (x < 0) and adjusted
/// paraffin (x ≥ 0), a drop on each half settles within ±5° of the same drop on a plate of
/// that material alone (the angle the model gives that solid; measured 1.0° and 3.8° apart),
/// and the two halves' angles lie far apart.
#[test]
fn a_two_material_plate_gives_each_half_its_angle() {
    let sim = settle(builtin::load("two-materials-coarse", &[]).unwrap(), SETTLE);
    let on_glass = half_angle(&sim, |x| x.x < 0.0);
    let on_paraffin = half_angle(&sim, |x| x.x >= 0.0);
    let (glass, glass_young) = settled("adhesion-glass-coarse");
    let (paraffin, paraffin_young) = settled("adhesion-paraffin-coarse");
    println!(
        "two materials: glass half {on_glass:.1}° (alone {glass:.1}°, Young {glass_young:.1}°), \
         paraffin half {on_paraffin:.1}° (alone {paraffin:.1}°, Young {paraffin_young:.1}°)"
    );
    assert!(
        (on_glass - glass).abs() <= 5.0,
        "glass half {on_glass:.1}° vs {glass:.1}°"
    );
    assert!(
        (on_paraffin - paraffin).abs() <= 5.0,
        "paraffin half {on_paraffin:.1}° vs {paraffin:.1}°"
    );
    assert!(on_paraffin - on_glass > 40.0);
}
