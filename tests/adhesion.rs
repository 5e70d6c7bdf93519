//! The wetting model `adhesion` (docs/wetting.md) on coarse drops (l0 = 0.15 mm, R = 1 mm,
//! consistent core): Newton's third law between liquid and solid, the energy it implies
//! never growing, a hydrophobic drop that ends at one angle from either side and then
//! rests, and a plate of two materials wetted particle by particle.

use nureru::measure::{contact_angle_half_deg, main_body};
use nureru::particles::{Kind, Vec3};
use nureru::scenario::{Scenario, builtin};
use nureru::step::Simulation;
use std::sync::OnceLock;

/// Simulated time of the settling runs [s]: the coarse drops stop moving by 0.1 s.
const SETTLE: f64 = 0.12;

/// A built-in scenario as it is, or with its centred hemisphere replaced by a cap of
/// `start_deg` (160°) holding the hemisphere's 687 particles.
fn drop_scenario(name: &str, start_deg: Option<f64>) -> Scenario {
    let mut text = builtin::text(name).expect("built-in").to_string();
    if let Some(theta) = start_deg {
        let hemi = "type = \"hemisphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0e-3\n";
        assert!(text.contains(hemi), "{name} has no centred hemisphere");
        let cap = format!(
            "type = \"cap\"\nbase_center = [0.0, 0.0, 0.0]\ncontact_angle_deg = {theta}\n\
             volume = 2.28e-9\n"
        );
        text = text.replace(hemi, &cap);
    }
    Scenario::from_toml(&text, name).expect("valid scenario")
}

/// The Young angle of a scenario's solid [deg].
fn young_angle(sc: &Scenario) -> f64 {
    let wetting = sc.resolve_wetting().ok().flatten();
    wetting
        .and_then(|w| w.young_angle_deg)
        .expect("a Young angle")
}

/// Top wall-layer height of a simulation.
fn wall_top(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    (0..p.len())
        .filter(|&i| p.kind[i] == Kind::Wall)
        .map(|i| p.pos[i].z)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Run `sc` for `time` seconds; also returns the kinetic energy at `mark` seconds [J].
fn settle(sc: Scenario, time: f64, mark: f64) -> (Simulation, f64) {
    let mut sim = nureru::run::simulation(&sc).expect("builds");
    let mut at_mark = f64::NAN;
    while sim.time < time - 1e-12 {
        if let Err(e) = sim.step() {
            panic!("step {}: {e}", sim.steps);
        }
        if at_mark.is_nan() && sim.time >= mark - 1e-12 {
            at_mark = sim.kinetic_energy();
        }
    }
    (sim, at_mark)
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

/// What a settling run found.
#[derive(Debug, Clone, Copy)]
struct Settled {
    /// θ/2 at [`SETTLE`] [deg].
    theta: f64,
    /// The solid's Young angle [deg].
    young: f64,
    /// Kinetic energy at 0.03 s, once the start's transient has passed, and at the end [J].
    kinetic: (f64, f64),
}

/// A built-in single-drop scenario run to [`SETTLE`] from its hemisphere or from a cap of
/// `start_deg`; each run once per test binary.
fn settled(name: &'static str, start_deg: Option<f64>) -> Settled {
    static RUNS: [OnceLock<Settled>; 3] = [const { OnceLock::new() }; 3];
    let slot = match (name, start_deg) {
        ("adhesion-glass-coarse", None) => 0,
        ("adhesion-paraffin-coarse", None) => 1,
        ("adhesion-paraffin-coarse", Some(_)) => 2,
        _ => panic!("no slot for {name}"),
    };
    *RUNS[slot].get_or_init(|| {
        let sc = drop_scenario(name, start_deg);
        let young = young_angle(&sc);
        let (sim, early) = settle(sc, SETTLE, 0.03);
        let theta = half_angle(&sim, |_| true);
        let kinetic = (early, sim.kinetic_energy());
        println!(
            "{name} from {start_deg:?}: θ/2 {theta:.1}° (Young {young:.1}°), kinetic {kinetic:?} J"
        );
        Settled {
            theta,
            young,
            kinetic,
        }
    })
}

/// Every liquid–solid pair force acts on both particles with opposite signs: the net
/// force the liquid gets through the model and the net reaction on the solid sum to zero
/// to round-off, on a drop that has moved off its lattice (200 steps).
#[test]
fn liquid_and_solid_forces_are_equal_and_opposite() {
    let (mut sim, _) = settle(
        drop_scenario("adhesion-glass-coarse", None),
        200.0 * 1.5e-5,
        0.0,
    );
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
    let sc = drop_scenario("adhesion-glass-coarse", None);
    let mut fresh = nureru::run::simulation(&sc).unwrap();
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
/// that material alone (the angle the model gives that solid; measured 0.9° and 0.6° apart),
/// and the two halves' angles lie 95° apart.
#[test]
fn a_two_material_plate_gives_each_half_its_angle() {
    let (sim, _) = settle(
        builtin::load("two-materials-coarse", &[]).unwrap(),
        SETTLE,
        0.0,
    );
    let on_glass = half_angle(&sim, |x| x.x < 0.0);
    let on_paraffin = half_angle(&sim, |x| x.x >= 0.0);
    let glass = settled("adhesion-glass-coarse", None);
    let paraffin = settled("adhesion-paraffin-coarse", None);
    println!(
        "two materials: glass half {on_glass:.1}° (alone {:.1}°, Young {:.1}°), paraffin half \
         {on_paraffin:.1}° (alone {:.1}°, Young {:.1}°)",
        glass.theta, glass.young, paraffin.theta, paraffin.young
    );
    for (half, alone, what) in [
        (on_glass, glass, "glass"),
        (on_paraffin, paraffin, "paraffin"),
    ] {
        assert!(
            (half - alone.theta).abs() <= 5.0,
            "{what} half {half:.1}° vs {:.1}° alone",
            alone.theta
        );
    }
    assert!(on_paraffin - on_glass > 70.0);
}

/// A hydrophobic drop (adjusted paraffin, Young 130°) ends at one angle whether its contact
/// line recedes (from the hemisphere) or advances (from a 160° cap): within 3° (measured
/// 135.9° and 134.4°). And it then rests: its kinetic energy at 0.12 s is no more than at
/// 0.03 s. (With the projection's operator built at r* instead of r^k the resting drop
/// spun up about the vertical from 0.07 s on, its kinetic energy doubling every 5 ms, and
/// fell to 80°: docs/resting-drop.md.)
#[test]
fn a_hydrophobic_drop_ends_at_one_angle_and_rests() {
    let receding = settled("adhesion-paraffin-coarse", None);
    let advancing = settled("adhesion-paraffin-coarse", Some(160.0));
    assert!(
        (receding.theta - advancing.theta).abs() <= 3.0,
        "{:.1}° from the hemisphere, {:.1}° from a 160° cap (Young {:.1}°)",
        receding.theta,
        advancing.theta,
        receding.young
    );
    for run in [receding, advancing] {
        let (early, end) = run.kinetic;
        assert!(
            end <= early,
            "kinetic energy {early:.2e} J at 0.03 s, {end:.2e} J at the end"
        );
    }
}

/// A second liquid with its own Kitazaki–Hata components: a coarse diiodomethane drop
/// (γ_l 50.8 mN/m, nearly dispersive) on adjusted paraffin, without gravity (its Bond number
/// at R = 1 mm is 0.64, which would flatten the cap the θ/2 method assumes), settles within
/// ±5° of its Young angle of 110.6° (measured 114.8° at the equilibrium stop).
#[test]
fn a_diiodomethane_drop_reaches_its_young_angle() {
    let set = [
        "fluid.material=\"diiodomethane\"".to_string(),
        "numerics.gravity=[0.0, 0.0, 0.0]".to_string(),
    ];
    let sc = builtin::load("adhesion-paraffin-coarse", &set).unwrap();
    let young = young_angle(&sc);
    let (sim, _) = settle(sc, SETTLE, 0.0);
    let theta = half_angle(&sim, |_| true);
    println!("diiodomethane on adjusted paraffin: θ/2 {theta:.1}° (Young {young:.1}°)");
    assert!(
        (theta - young).abs() <= 5.0,
        "θ/2 {theta:.1}° vs Young {young:.1}°"
    );
}
