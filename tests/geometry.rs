//! Initial particles built from scenarios (docs/method.md §13, §2): the paper's droplet set-up
//! (2,222 liquid, 10,000 wall + 30,000 dummy), box counts with inclusive particle-centre
//! extents, and tanks whose wall layer lies exactly one spacing from the fluid.

use nureru::particles::{Kind, Vec3};
use nureru::scenario::{Scenario, builtin};
use nureru::step::Simulation;
use std::collections::{HashMap, HashSet};

fn build(text: &str) -> Simulation {
    let sc = Scenario::from_toml(text, "geometry.toml").unwrap_or_else(|e| panic!("{e}"));
    nureru::run::simulation(&sc).unwrap_or_else(|(k, m)| panic!("{k}: {m}"))
}

fn builtin_sim(name: &str) -> Simulation {
    let sc = builtin::load(name, &[]).unwrap_or_else(|e| panic!("{e}"));
    nureru::run::simulation(&sc).unwrap_or_else(|(k, m)| panic!("{k}: {m}"))
}

/// Positions of the particles of one kind.
fn of_kind(sim: &Simulation, kind: Kind) -> Vec<Vec3> {
    let p = &sim.particles;
    (0..p.len())
        .filter(|&i| p.kind[i] == kind)
        .map(|i| p.pos[i])
        .collect()
}

/// Smallest distance between a point of `a` and a point of `b`, searched with a bucket grid
/// of cell size `h`; only pairs closer than `h` are guaranteed to be seen, so a result below
/// `h` is exact (`f64::INFINITY` when no pair is that close).
fn min_distance(a: &[Vec3], b: &[Vec3], h: f64) -> f64 {
    let cell = |p: &Vec3| [0, 1, 2].map(|k| (p[k] / h).floor() as i64);
    let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (j, p) in b.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(j);
    }
    let mut best = f64::INFINITY;
    for p in a {
        let c = cell(p);
        for dz in -1..=1 {
            for dy in -1..=1 {
                for dx in -1..=1 {
                    if let Some(v) = grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) {
                        for &j in v {
                            best = best.min((b[j] - p).norm());
                        }
                    }
                }
            }
        }
    }
    best
}

/// Lattice points (i, j, k) with k ≥ 0 and i² + j² + k² < r² (strict) or ≤ r².
fn hemisphere_count(r: i64, strict: bool) -> usize {
    let mut n = 0;
    for k in 0..=r {
        for j in -r..=r {
            for i in -r..=r {
                let s = i * i + j * j + k * k;
                if (strict && s < r * r) || (!strict && s <= r * r) {
                    n += 1;
                }
            }
        }
    }
    n
}

#[test]
fn hemisphere_lattice_counts_match_method_10_1() {
    assert_eq!(hemisphere_count(10, true), 2222);
    assert_eq!(hemisphere_count(10, false), 2243);
}

#[test]
fn droplet_paper_has_the_papers_particle_counts() {
    let sim = builtin_sim("droplet-paper");
    let l0 = sim.radii.l0;
    let p = &sim.particles;
    assert_eq!(p.n_fluid(), 2222, "liquid particles (strict hemisphere)");
    assert_eq!(p.count(Kind::Fluid), 2222);
    assert_eq!(p.count(Kind::Wall), 10_000);
    assert_eq!(p.count(Kind::Dummy), 30_000);
    assert_eq!(p.len() - p.n_fluid(), 40_000, "wall + dummy");
    assert!(p.kind[..p.n_fluid()].iter().all(|&k| k == Kind::Fluid));

    // The fluid is exactly the strict hemisphere i² + j² + k² < 100, k ≥ 0.
    let fluid: HashSet<[i64; 3]> = of_kind(&sim, Kind::Fluid)
        .iter()
        .map(|x| {
            let k = [0, 1, 2].map(|a| (x[a] / l0).round() as i64);
            for a in 0..3 {
                assert!(
                    (x[a] - k[a] as f64 * l0).abs() < 1e-12 * l0,
                    "{x} off lattice"
                );
            }
            k
        })
        .collect();
    assert_eq!(fluid.len(), 2222, "no duplicate positions");
    assert!(
        fluid
            .iter()
            .all(|k| k[2] >= 0 && k[0] * k[0] + k[1] * k[1] + k[2] * k[2] < 100)
    );

    // First liquid layer one spacing above the single wall layer; dummies below it.
    let walls = of_kind(&sim, Kind::Wall);
    let dummies = of_kind(&sim, Kind::Dummy);
    assert!(walls.iter().all(|w| (w.z + l0).abs() < 1e-12 * l0));
    let zmin_fluid = of_kind(&sim, Kind::Fluid)
        .iter()
        .map(|x| x.z)
        .fold(f64::INFINITY, f64::min);
    assert!(zmin_fluid.abs() < 1e-12 * l0, "{zmin_fluid}");
    let fl = of_kind(&sim, Kind::Fluid);
    let d = min_distance(&fl, &walls, 1.5 * l0);
    assert!((d - l0).abs() < 1e-12 * l0, "fluid–wall {d:e}");
    let d = min_distance(&fl, &dummies, 2.5 * l0);
    assert!((d - 2.0 * l0).abs() < 1e-12 * l0, "fluid–dummy {d:e}");
    // Dummy layers at z = -2, -3, -4 l0, 10,000 each.
    for layer in 2..=4 {
        let n = dummies
            .iter()
            .filter(|x| (x.z + layer as f64 * l0).abs() < 1e-9 * l0)
            .count();
        assert_eq!(n, 10_000, "dummy layer {layer}");
    }
}

const ONE_BOX: &str = r#"name = "box"

[numerics]
l0 = 1.0e-4
dt = 1.0e-5
steps = 1

[fluid]
material = "water"

[[geometry]]
type = "box"
min = [0.0, 0.0, 0.0]
max = [5.0e-4, 3.0e-4, 2.0e-4]
"#;

#[test]
fn box_counts_are_inclusive_particle_centre_extents() {
    // 6 × 4 × 3: both ends included, even where max / l0 is 2.9999999999999996.
    let (hi_y, l0): (f64, f64) = (3.0e-4, 1.0e-4);
    assert!(hi_y / l0 < 3.0, "the test exercises the tolerance");
    let sim = build(ONE_BOX);
    assert_eq!(sim.particles.n_fluid(), 72);
    assert_eq!(sim.particles.len(), 72, "no solid");
    let fl = of_kind(&sim, Kind::Fluid);
    let hi = fl.iter().fold(Vec3::repeat(f64::MIN), |m, p| m.sup(p));
    let lo = fl.iter().fold(Vec3::repeat(f64::MAX), |m, p| m.inf(p));
    assert!(
        (hi - Vec3::new(5.0, 3.0, 2.0) * l0).norm() < 1e-12 * l0,
        "{hi}"
    );
    assert!(lo.norm() < 1e-12 * l0, "{lo}");

    // Extents that are not lattice points round inwards: [0.4, 5.6] l0 → 1..5 (5 points).
    let text = ONE_BOX
        .replace("min = [0.0, 0.0, 0.0]", "min = [0.4e-4, 0.0, 0.0]")
        .replace("max = [5.0e-4,", "max = [5.6e-4,");
    assert_eq!(build(&text).particles.n_fluid(), 5 * 4 * 3);

    // Two overlapping boxes merge: 6×4×3 ∪ (shifted by 3 l0 in x) = 9×4×3.
    let text = format!(
        "{ONE_BOX}\n[[geometry]]\ntype = \"box\"\nmin = [3.0e-4, 0.0, 0.0]\nmax = [8.0e-4, 3.0e-4, 2.0e-4]\n"
    );
    assert_eq!(build(&text).particles.n_fluid(), 9 * 4 * 3);

    // With a plate 10 × 10 (1 wall + 3 dummy layers) one spacing below.
    let text = format!(
        "{ONE_BOX}\n[[geometry]]\ntype = \"plate\"\ncenter = [2.0e-4, 1.0e-4, -1.0e-4]\ncount = [10, 10]\n"
    );
    let sim = build(&text);
    assert_eq!(sim.particles.n_fluid(), 72);
    assert_eq!(sim.particles.count(Kind::Wall), 100);
    assert_eq!(sim.particles.count(Kind::Dummy), 300);
    let d = min_distance(
        &of_kind(&sim, Kind::Fluid),
        &of_kind(&sim, Kind::Wall),
        1.5 * l0,
    );
    assert!((d - l0).abs() < 1e-12 * l0, "{d:e}");
}

#[test]
fn hemisphere_off_origin_and_sphere_counts() {
    // Translation by a lattice vector keeps the strict count.
    let text = ONE_BOX.replace(
        "type = \"box\"\nmin = [0.0, 0.0, 0.0]\nmax = [5.0e-4, 3.0e-4, 2.0e-4]",
        "type = \"hemisphere\"\ncenter = [3.0e-4, -2.0e-4, 5.0e-4]\nradius = 1.0e-3",
    );
    assert_eq!(build(&text).particles.n_fluid(), 2222);
    // Full sphere of radius 10 l0: both halves minus the shared k = 0 disc.
    let disc = {
        let mut n = 0;
        for j in -10i64..=10 {
            for i in -10i64..=10 {
                if i * i + j * j < 100 {
                    n += 1;
                }
            }
        }
        n
    };
    let text = ONE_BOX.replace(
        "type = \"box\"\nmin = [0.0, 0.0, 0.0]\nmax = [5.0e-4, 3.0e-4, 2.0e-4]",
        "type = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0e-3",
    );
    assert_eq!(
        build(&text).particles.n_fluid(),
        2 * hemisphere_count(10, true) - disc
    );
}

#[test]
fn ellipsoid_selects_the_lattice_points_inside_it() {
    // Equal semi-axes: exactly the sphere's points.
    let shape = |body: &str| {
        ONE_BOX.replace(
            "type = \"box\"\nmin = [0.0, 0.0, 0.0]\nmax = [5.0e-4, 3.0e-4, 2.0e-4]",
            body,
        )
    };
    let sphere = build(&shape(
        "type = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0e-3",
    ));
    let round = build(&shape(
        "type = \"ellipsoid\"\ncenter = [0.0, 0.0, 0.0]\nsemi_axes = [1.0e-3, 1.0e-3, 1.0e-3]",
    ));
    assert_eq!(round.particles.n_fluid(), sphere.particles.n_fluid());
    // A spheroid 8 × 8 × 12.5 l0: as many points as its volume 4/3 π a b c / l0³ = 3,351
    // within 1 %, reaching ±12 l0 along z but only ±7 l0 along x, and symmetric.
    let sim = build(&shape(
        "type = \"ellipsoid\"\ncenter = [0.0, 0.0, 0.0]\nsemi_axes = [8.0e-4, 8.0e-4, 12.5e-4]",
    ));
    let pos = of_kind(&sim, Kind::Fluid);
    let volume = 4.0 / 3.0 * std::f64::consts::PI * 8.0 * 8.0 * 12.5;
    assert!(
        (pos.len() as f64 / volume - 1.0).abs() < 0.01,
        "{} points against {volume:.0}",
        pos.len()
    );
    let extent = |a: usize| {
        pos.iter()
            .map(|p| (p[a] / 1.0e-4).round().abs())
            .fold(0.0, f64::max)
    };
    assert_eq!((extent(0), extent(1), extent(2)), (7.0, 7.0, 12.0));
    let mean: Vec3 = pos.iter().sum::<Vec3>() / pos.len() as f64;
    assert!(mean.norm() < 1e-12, "{mean:?}");
}

/// Counts of solid particles of an open (or closed) tank around inner lattice extents
/// `n` (points per axis), with `w` wall and `d` dummy layers.
fn tank_counts(n: [i64; 3], w: i64, d: i64, closed: bool) -> (usize, usize) {
    // Points within `t` layers outside the inner box, open top: extend below only in z.
    let shell = |t: i64| {
        let top = if closed { t } else { 0 };
        ((n[0] + 2 * t) * (n[1] + 2 * t) * (n[2] + t + top) - n[0] * n[1] * n[2]) as usize
    };
    let walls = shell(w);
    (walls, shell(w + d) - walls)
}

#[test]
fn hydrostatic_tank_walls_are_one_spacing_from_the_fluid() {
    let sim = builtin_sim("hydrostatic");
    let l0 = sim.radii.l0;
    assert_eq!(sim.particles.n_fluid(), 8000);
    // Inner space 0..19 × 0..19 × 0..26 (lattice indices), open top, 1 wall + 3 dummy.
    let (walls, dummies) = tank_counts([20, 20, 27], 1, 3, false);
    assert_eq!((walls, dummies), (2752, 10752));
    assert_eq!(sim.particles.count(Kind::Wall), walls);
    assert_eq!(sim.particles.count(Kind::Dummy), dummies);

    let fl = of_kind(&sim, Kind::Fluid);
    let solid: Vec<Vec3> = of_kind(&sim, Kind::Wall)
        .into_iter()
        .chain(of_kind(&sim, Kind::Dummy))
        .collect();
    let d = min_distance(&fl, &solid, 1.5 * l0);
    assert!(
        (d - l0).abs() < 1e-12 * l0,
        "fluid–solid {d:e} vs l0 {l0:e}"
    );
    let d = min_distance(&fl, &of_kind(&sim, Kind::Dummy), 2.5 * l0);
    assert!((d - 2.0 * l0).abs() < 1e-12 * l0, "fluid–dummy {d:e}");
    // Every wall particle is one spacing from the fluid *space* (inner box), not further.
    let inner_lo = Vec3::zeros();
    let inner_hi = Vec3::new(19.0, 19.0, 26.0) * l0;
    for w in of_kind(&sim, Kind::Wall) {
        let gap = (w - w.sup(&inner_lo).inf(&inner_hi)).amax();
        assert!(
            (gap - l0).abs() < 1e-9 * l0,
            "wall at {w} is {gap:e} from the inner box"
        );
    }
}

#[test]
fn dam_break_tank_walls_are_one_spacing_from_the_fluid() {
    let sim = builtin_sim("dam-break");
    let l0 = sim.radii.l0;
    // Column 0..0.0543 × 0..0.0086 × 0..0.1115 at l0 = 2.8575 mm: 20 × 4 × 40.
    assert_eq!(sim.particles.n_fluid(), 20 * 4 * 40);
    // Tank inner extents 0..100 × 0..3 × 0..60.
    let (walls, dummies) = tank_counts([101, 4, 61], 1, 3, false);
    assert_eq!(sim.particles.count(Kind::Wall), walls);
    assert_eq!(sim.particles.count(Kind::Dummy), dummies);
    let fl = of_kind(&sim, Kind::Fluid);
    let solid: Vec<Vec3> = of_kind(&sim, Kind::Wall)
        .into_iter()
        .chain(of_kind(&sim, Kind::Dummy))
        .collect();
    let d = min_distance(&fl, &solid, 1.5 * l0);
    assert!(
        (d - l0).abs() < 1e-12 * l0,
        "fluid–solid {d:e} vs l0 {l0:e}"
    );
}

/// `dam-break-3d` has the reference code's 3-D layout: 9,826 fluid and 37,676 solid particles.
#[test]
fn dam_break_3d_has_the_reference_layout() {
    let sim = builtin_sim("dam-break-3d");
    assert_eq!(sim.particles.n_fluid(), 17 * 17 * 34);
    // Inner space 67 × 17 × 41 lattice points, open top, 2 wall + 2 dummy layers.
    let (walls, dummies) = tank_counts([67, 17, 41], 2, 2, false);
    assert_eq!(walls + dummies, 37_676);
    assert_eq!(sim.particles.count(Kind::Wall), walls);
    assert_eq!(sim.particles.count(Kind::Dummy), dummies);
}

#[test]
fn closed_tank_has_a_lid() {
    let text = r#"name = "closed"

[numerics]
l0 = 1.0e-3
dt = 1.0e-4
steps = 1

[fluid]
material = "water"

[[geometry]]
type = "box"
min = [0.0, 0.0, 0.0]
max = [4.0e-3, 4.0e-3, 4.0e-3]

[[geometry]]
type = "tank"
min = [0.0, 0.0, 0.0]
max = [4.0e-3, 4.0e-3, 4.0e-3]
wall_layers = 2
dummy_layers = 2
closed = true
"#;
    let sim = build(text);
    let l0 = 1.0e-3;
    assert_eq!(sim.particles.n_fluid(), 125);
    let (walls, dummies) = tank_counts([5, 5, 5], 2, 2, true);
    assert_eq!(sim.particles.count(Kind::Wall), walls);
    assert_eq!(sim.particles.count(Kind::Dummy), dummies);
    let fl = of_kind(&sim, Kind::Fluid);
    let walls = of_kind(&sim, Kind::Wall);
    let d = min_distance(&fl, &walls, 1.5 * l0);
    assert!((d - l0).abs() < 1e-12 * l0, "{d:e}");
    // Wall above the top fluid layer (the lid).
    let top = fl.iter().map(|p| p.z).fold(f64::MIN, f64::max);
    assert!(walls.iter().any(|w| (w.z - top - l0).abs() < 1e-9 * l0));
    // Two wall layers: dummies start three spacings out.
    let d = min_distance(&fl, &of_kind(&sim, Kind::Dummy), 3.5 * l0);
    assert!((d - 3.0 * l0).abs() < 1e-12 * l0, "{d:e}");
}

/// The θ/2 measurement (eq. 46, l = contact diameter) on lattice caps. A cap built with its
/// base on the first liquid layer sits half a spacing above the wall surface, and its
/// particles reach l0/2 beyond their centres, so the geometric angle of the particle volume
/// is θ_eff with cos θ_eff = (R cos θ − l0/2) / (R + l0/2); the method must find it to 2°.
#[test]
fn half_angle_method_on_lattice_caps() {
    use nureru::geometry::cap_radius;
    use nureru::measure::contact_angle_half_deg;
    let (l0, volume) = (1.0e-4, 2.0944e-9);
    for theta in [60.0f64, 90.0, 120.0] {
        let r = cap_radius(volume, theta.to_radians());
        let eff = ((r * theta.to_radians().cos() - 0.5 * l0) / (r + 0.5 * l0))
            .acos()
            .to_degrees();
        let text = format!(
            r#"
name = "cap"
[numerics]
l0 = 1.0e-4
dt = 1.0e-5
steps = 1
[fluid]
material = "water"
[[geometry]]
type = "cap"
base_center = [0.0, 0.0, 0.0]
contact_angle_deg = {theta}
volume = 2.0944e-9
[[geometry]]
type = "plate"
center = [0.0, 0.0, -1.0e-4]
count = [60, 60]
"#
        );
        let sc = nureru::scenario::Scenario::from_toml(&text, "cap").expect("valid");
        let sim = nureru::run::simulation(&sc).expect("geometry");
        let nf = sim.particles.n_fluid();
        let got = contact_angle_half_deg(&sim.particles.pos[..nf], -1.0e-4, 1.0e-4).expect("angle");
        println!(
            "cap {theta} deg (geometric {eff:.2}): theta/2 method gives {got:.2} deg ({nf} particles)"
        );
        assert!(
            (got - eff).abs() < 2.0,
            "cap {theta}: measured {got}, geometric {eff}"
        );
    }
}

/// A drop that has left the plate has no contact angle: the 90° lattice cap on its plate is
/// measured by all three methods (θ/2 within 2° of its geometric angle 92.7°, see above:
/// cos θ_eff = (R cos 90° − l0/2) / (R + l0/2) with R = 1 mm), the same cap lifted
/// by three spacings by none, nor the same cap fallen below the plate.
#[test]
fn a_drop_off_the_plate_has_no_contact_angle() {
    use nureru::measure::contact_angles;
    let text = "name = \"cap\"\n[numerics]\nl0 = 1.0e-4\ndt = 1.0e-5\nsteps = 1\n[fluid]\nmaterial = \"water\"\n\
        [[geometry]]\ntype = \"cap\"\nbase_center = [0.0, 0.0, 0.0]\ncontact_angle_deg = 90.0\nvolume = 2.0944e-9\n";
    let sc = nureru::scenario::Scenario::from_toml(text, "cap").expect("valid");
    let sim = nureru::run::simulation(&sc).expect("geometry");
    let nf = sim.particles.n_fluid();
    let pos = &sim.particles.pos[..nf];
    let top = pos.iter().map(|p| p.z).fold(f64::MIN, f64::max);
    let surface: Vec<bool> = pos
        .iter()
        .map(|p| p.z == 0.0 || (p.norm() > top - 1.5e-4))
        .collect();
    let (wall_top, l0) = (-1.0e-4, 1.0e-4);
    let on = contact_angles(pos, &surface, wall_top, l0);
    let half = on.half.expect("on the plate: θ/2");
    let eff = (-0.5 * l0 / (1.0e-3 + 0.5 * l0)).acos().to_degrees();
    assert!((half - eff).abs() < 2.0, "θ/2 {half} vs {eff}");
    assert!(on.fit.is_some() && on.volume.is_some(), "{on:?}");
    let lifted: Vec<_> = pos
        .iter()
        .map(|p| p + nureru::particles::Vec3::new(0.0, 0.0, 3.0 * l0))
        .collect();
    let off = contact_angles(&lifted, &surface, wall_top, l0);
    assert_eq!(off, Default::default(), "lifted drop measured: {off:?}");
    // Run off the plate's edge and fallen below it (the last frames of a drop that jumped):
    // no angle either, where θ/2 used to come out negative.
    let fallen: Vec<_> = pos
        .iter()
        .map(|p| p - nureru::particles::Vec3::new(0.0, 0.0, 30.0 * l0))
        .collect();
    let below = contact_angles(&fallen, &surface, wall_top, l0);
    assert_eq!(below, Default::default(), "fallen drop measured: {below:?}");
    // One particle sunk between the wall particles (0.3 l0 above their centres, as seen in
    // runs) does not change the contact radius: the first layer is still the layer on the
    // wall, not the band just above that one particle.
    let mut sunk = pos.to_vec();
    let centre = sunk
        .iter()
        .position(|p| p.z == 0.0 && p.x.abs() < 1e-9 && p.y.abs() < 1e-9)
        .expect("a particle at the centre of the base");
    sunk[centre].z = wall_top + 0.3 * l0;
    let a0 = nureru::measure::contact_radius(pos, wall_top, l0).expect("radius");
    let a1 = nureru::measure::contact_radius(&sunk, wall_top, l0).expect("radius");
    assert!((a1 - a0).abs() < 1e-12, "contact radius {a0:e} -> {a1:e}");
    let moved = contact_angles(&sunk, &surface, wall_top, l0);
    assert!((moved.half.expect("θ/2") - half).abs() < 1e-9, "{moved:?}");
}
