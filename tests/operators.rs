//! MPS operators against the lattice facts of docs/method.md §3 and §8: weight values,
//! lattice constants, first-order exactness of the Iribe–Nakaza gradient on a disordered
//! lattice (and the lack of it for the plain Koshizuka–Oka gradient), exactness of the
//! Laplacian and divergence on the perfect lattice, and flat-surface number densities.

use nureru::kernel::{LatticeConstants, Radii, weight};
use nureru::operators::iribe_nakaza2010;
use nureru::operators::koshizuka_oka1996::{divergence, laplacian, laplacian_vec, number_density};
use nureru::operators::{Among, Cloud, moment_matrix};
use nureru::particles::{Kind, Vec3};

/// Particle spacing used throughout [m] (the paper's 0.1 mm).
const L0: f64 = 1.0e-4;

/// Lattice points `L0·(i, j, k)` with each index in its inclusive range, plus their
/// integer indices.
fn lattice(
    x: std::ops::RangeInclusive<i64>,
    y: std::ops::RangeInclusive<i64>,
    z: std::ops::RangeInclusive<i64>,
) -> (Vec<Vec3>, Vec<[i64; 3]>) {
    let (mut pos, mut idx) = (Vec::new(), Vec::new());
    for k in z {
        for j in y.clone() {
            for i in x.clone() {
                pos.push(Vec3::new(i as f64, j as f64, k as f64) * L0);
                idx.push([i, j, k]);
            }
        }
    }
    (pos, idx)
}

/// All j != i with |r_j - r_i| < re, by brute force.
fn neighbours(i: usize, pos: &[Vec3], re: f64) -> Vec<u32> {
    (0..pos.len())
        .filter(|&j| j != i && (pos[j] - pos[i]).norm() < re)
        .map(|j| j as u32)
        .collect()
}

fn index_of(idx: &[[i64; 3]], target: [i64; 3]) -> usize {
    idx.iter()
        .position(|&k| k == target)
        .expect("point is on the lattice")
}

/// Deterministic 64-bit LCG (Knuth's MMIX constants) giving uniform numbers in [-1, 1).
struct Lcg(u64);

impl Lcg {
    fn next_unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        // Top 53 bits → [0, 1), then to [-1, 1).
        let u = (self.0 >> 11) as f64 / (1u64 << 53) as f64;
        2.0 * u - 1.0
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn weight_values_match_method_4_1() {
    // w(l0) with re in units of l0, and in metres (the function only sees r/re).
    assert!(
        (weight(1.0, 2.1) - 0.274376).abs() < 1e-6,
        "{}",
        weight(1.0, 2.1)
    );
    assert!(
        (weight(1.0, 3.1) - 0.458897).abs() < 1e-6,
        "{}",
        weight(1.0, 3.1)
    );
    assert!((weight(L0, 2.1 * L0) - 0.274376).abs() < 1e-6);
    assert!((weight(L0, 3.1 * L0) - 0.458897).abs() < 1e-6);
    assert_eq!(weight(0.0, 2.1 * L0), 1.0);
    assert_eq!(weight(0.0, 3.1 * L0), 1.0);
    assert_eq!(weight(2.1 * L0, 2.1 * L0), 0.0);
    assert_eq!(weight(3.1 * L0, 3.1 * L0), 0.0);
    assert_eq!(weight(4.0 * L0, 3.1 * L0), 0.0);
    // Continuous at re: just inside is tiny and positive.
    let w = weight(2.1 * L0 * (1.0 - 1e-6), 2.1 * L0);
    assert!(w > 0.0 && w < 1e-11, "{w}");
}

#[test]
fn lattice_constants_match_method_12_2() {
    let g = LatticeConstants::compute(L0, 2.1 * L0);
    assert_eq!(g.neighbours, 32);
    assert!((g.n0 - 3.185199).abs() < 1e-6, "n0(2.1) = {}", g.n0);
    assert!((g.re - 2.1 * L0).abs() < 1e-18);

    let l = LatticeConstants::compute(L0, 3.1 * L0);
    assert_eq!(l.neighbours, 122);
    assert!((l.n0 - 11.659399).abs() < 1e-6, "n0(3.1) = {}", l.n0);
    let lam = l.lambda / (L0 * L0);
    assert!((lam - 2.935353).abs() < 1e-6, "λ(3.1) = {lam} l0²");

    // Radii::new uses the same constants.
    let r = Radii::new(L0, 2.1, 3.1, 2.1);
    assert_eq!(r.grad, g);
    assert_eq!(r.nd, g);
    assert_eq!(r.lap, l);
    assert!((r.max() - 3.1 * L0).abs() < 1e-18);

    // Independent check by brute force over a lattice cloud with this file's helpers.
    let (pos, idx) = lattice(-4..=4, -4..=4, -4..=4);
    let c = index_of(&idx, [0, 0, 0]);
    let nb = neighbours(c, &pos, 3.1 * L0);
    assert_eq!(nb.len(), 122);
    let n: f64 = nb
        .iter()
        .map(|&j| weight((pos[j as usize] - pos[c]).norm(), 3.1 * L0))
        .sum();
    assert!((n - 11.659399).abs() < 1e-6, "{n}");
}

/// Perturbed 9×9×9 lattice (±0.2 l0 per component, deterministic), all fluid.
fn perturbed_cloud() -> (Vec<Vec3>, Vec<[i64; 3]>) {
    let (mut pos, idx) = lattice(-4..=4, -4..=4, -4..=4);
    let mut rng = Lcg(0x5EED_1234_ABCD_0001);
    for p in pos.iter_mut() {
        let d = Vec3::new(rng.next_unit(), rng.next_unit(), rng.next_unit()) * (0.2 * L0);
        *p += d;
    }
    (pos, idx)
}

/// Interior particles: their whole 2.1 l0 neighbourhood lies inside the cloud.
fn interior(idx: &[[i64; 3]]) -> Vec<usize> {
    (0..idx.len())
        .filter(|&i| idx[i].iter().all(|&k| k.abs() <= 1))
        .collect()
}

#[test]
fn iribe_nakaza_gradient_exact_for_linear_field_on_disordered_lattice() {
    let (pos, idx) = perturbed_cloud();
    let kind = vec![Kind::Fluid; pos.len()];
    let cloud = Cloud {
        pos: &pos,
        kind: &kind,
    };
    let lc = LatticeConstants::compute(L0, 2.1 * L0);
    // φ = a + b·r with a gradient of a typical hydrostatic size [Pa/m].
    let a = 123.4;
    let b = Vec3::new(3.0e3, -7.5e3, 9.81e3);
    let phi: Vec<f64> = pos.iter().map(|p| a + b.dot(p)).collect();

    let inner = interior(&idx);
    assert_eq!(inner.len(), 27);
    let (mut worst_in, mut worst_ko) = (0.0f64, 0.0f64);
    let mut sum_ko = 0.0;
    for &i in &inner {
        let nb = neighbours(i, &pos, 2.1 * L0);
        let g = iribe_nakaza2010::gradient(i, &nb, &cloud, &phi, &lc);
        let e_in = (g - b).norm() / b.norm();
        worst_in = worst_in.max(e_in);

        // Plain Koshizuka–Oka gradient (L2), computed here: (d/n0) Σ (φj−φi) r_ij/r² w.
        let mut s = Vec3::zeros();
        for &j in &nb {
            let j = j as usize;
            let r = pos[j] - pos[i];
            let r2 = r.norm_squared();
            s += r * ((phi[j] - phi[i]) / r2 * weight(r2.sqrt(), lc.re));
        }
        let g_ko = s * (3.0 / lc.n0);
        let e_ko = (g_ko - b).norm() / b.norm();
        worst_ko = worst_ko.max(e_ko);
        sum_ko += e_ko;

        // The corrective matrix really differs from I here (the test is not trivial).
        let m = moment_matrix(i, &nb, &cloud, Among::PressureCarrying, &lc);
        assert!((m - nalgebra::Matrix3::identity()).norm() > 1e-3, "M = {m}");
    }
    let mean_ko = sum_ko / inner.len() as f64;
    assert!(
        worst_in < 1e-10,
        "Iribe–Nakaza worst relative error {worst_in:e}"
    );
    // Fact: the plain gradient is not first-order consistent on a disordered lattice.
    assert!(
        mean_ko > 1e-3,
        "plain gradient mean relative error {mean_ko:e} (worst {worst_ko:e})"
    );
    eprintln!("IN worst {worst_in:e}; KO mean {mean_ko:e}, worst {worst_ko:e}");
}

#[test]
fn iribe_nakaza_equals_plain_gradient_on_perfect_lattice() {
    let (pos, idx) = lattice(-3..=3, -3..=3, -3..=3);
    let kind = vec![Kind::Fluid; pos.len()];
    let cloud = Cloud {
        pos: &pos,
        kind: &kind,
    };
    let lc = LatticeConstants::compute(L0, 2.1 * L0);
    let b = Vec3::new(-2.0e4, 1.0e3, 5.0e2);
    let phi: Vec<f64> = pos.iter().map(|p| 7.0 + b.dot(p)).collect();
    let c = index_of(&idx, [0, 0, 0]);
    let nb = neighbours(c, &pos, 2.1 * L0);
    let m = moment_matrix(c, &nb, &cloud, Among::PressureCarrying, &lc);
    assert!(
        (m - nalgebra::Matrix3::identity()).norm() < 1e-12,
        "M = {m}"
    );
    let g = iribe_nakaza2010::gradient(c, &nb, &cloud, &phi, &lc);
    assert!((g - b).norm() / b.norm() < 1e-10, "{g} vs {b}");
}

#[test]
fn laplacian_of_quadratic_field_exact_on_perfect_lattice() {
    let (pos, idx) = lattice(-4..=4, -4..=4, -4..=4);
    let kind = vec![Kind::Fluid; pos.len()];
    let cloud = Cloud {
        pos: &pos,
        kind: &kind,
    };
    let lc = LatticeConstants::compute(L0, 3.1 * L0);
    let (al, be, ga) = (2.0e6, -5.0e5, 7.0e6);
    let lin = Vec3::new(1.0e3, -2.0e3, 3.0e2);
    // Offset the origin so the linear part of the Taylor expansion is non-zero at i.
    let o = Vec3::new(0.3, -0.7, 1.1) * L0;
    let phi: Vec<f64> = pos
        .iter()
        .map(|p| {
            let q = p - o;
            al * q.x * q.x + be * q.y * q.y + ga * q.z * q.z + lin.dot(&q) + 4.0
        })
        .collect();
    let expect = 2.0 * (al + be + ga);
    for centre in [[0, 0, 0], [1, 0, -1]] {
        let c = index_of(&idx, centre);
        let nb = neighbours(c, &pos, 3.1 * L0);
        assert_eq!(nb.len(), 122);
        let lap = laplacian(c, &nb, &cloud, &phi, &lc);
        assert!(rel(lap, expect) < 1e-10, "lap = {lap}, expected {expect}");
    }

    // Vector version: each component is its own quadratic.
    let f: Vec<Vec3> = pos
        .iter()
        .map(|p| Vec3::new(al * p.x * p.x, be * p.y * p.y + ga * p.z * p.z, p.x))
        .collect();
    let c = index_of(&idx, [0, 0, 0]);
    let nb = neighbours(c, &pos, 3.1 * L0);
    let lv = laplacian_vec(c, &nb, &cloud, &f, &lc);
    assert!(rel(lv.x, 2.0 * al) < 1e-10, "{lv}");
    assert!(rel(lv.y, 2.0 * (be + ga)) < 1e-10, "{lv}");
    assert!(lv.z.abs() < 1e-10 * (2.0 * al), "{lv}");
}

#[test]
fn divergence_of_linear_velocity_field_exact_on_perfect_lattice() {
    let (pos, idx) = lattice(-3..=3, -3..=3, -3..=3);
    let kind = vec![Kind::Fluid; pos.len()];
    let cloud = Cloud {
        pos: &pos,
        kind: &kind,
    };
    let lc = LatticeConstants::compute(L0, 2.1 * L0);
    // Velocity gradient A [1/s], deliberately non-symmetric with off-diagonal terms.
    let a = nalgebra::Matrix3::new(3.0, 1.5, -2.0, 0.7, -1.2, 4.0, 2.5, -0.3, 0.4);
    let u0 = Vec3::new(0.01, -0.02, 0.03);
    let vel: Vec<Vec3> = pos.iter().map(|p| u0 + a * p).collect();
    let c = index_of(&idx, [0, 0, 0]);
    let nb = neighbours(c, &pos, 2.1 * L0);
    let d = divergence(c, &nb, &cloud, &vel, &lc);
    let tr = a.trace();
    assert!(rel(d, tr) < 1e-10, "div = {d}, trace = {tr}");
}

#[test]
fn number_density_below_a_flat_surface() {
    // Half-space z ≤ 0, top layer at z = 0.
    let (pos, idx) = lattice(-4..=4, -4..=4, -6..=0);
    let lc = LatticeConstants::compute(L0, 2.1 * L0);
    let expected = [0.7407, 0.9993, 1.0000];
    for (depth, want) in expected.iter().enumerate() {
        let c = index_of(&idx, [0, 0, -(depth as i64)]);
        let nb = neighbours(c, &pos, 2.1 * L0);
        let ratio = number_density(c, &nb, &pos, &lc) / lc.n0;
        assert!(
            (ratio - want).abs() < 1e-4,
            "layer {depth}: n/n0 = {ratio:.6}, expected {want}"
        );
    }
    // A bulk particle has exactly n0.
    let (pos, idx) = lattice(-3..=3, -3..=3, -3..=3);
    let c = index_of(&idx, [0, 0, 0]);
    let nb = neighbours(c, &pos, 2.1 * L0);
    assert!((number_density(c, &nb, &pos, &lc) - lc.n0).abs() < 1e-12);
}

#[test]
fn iribe_nakaza_gradient_exact_next_to_a_wall_with_dummies() {
    // Perturbed fluid above z = 0, one unperturbed wall layer at z = -1 and dummies below.
    // Dummies carry no pressure (NaN here): they must not enter the gradient or its matrix.
    let (mut pos, idx) = lattice(-4..=4, -4..=4, -4..=3);
    let kind: Vec<Kind> = idx
        .iter()
        .map(|k| match k[2] {
            z if z >= 0 => Kind::Fluid,
            -1 => Kind::Wall,
            _ => Kind::Dummy,
        })
        .collect();
    let mut rng = Lcg(42);
    for (p, k) in pos.iter_mut().zip(&kind) {
        if *k == Kind::Fluid {
            *p += Vec3::new(rng.next_unit(), rng.next_unit(), rng.next_unit()) * (0.2 * L0);
        }
    }
    let cloud = Cloud {
        pos: &pos,
        kind: &kind,
    };
    let lc = LatticeConstants::compute(L0, 2.1 * L0);
    let b = Vec3::new(1.0e3, 2.0e3, -9.81e3);
    let phi: Vec<f64> = pos
        .iter()
        .zip(&kind)
        .map(|(p, k)| {
            if *k == Kind::Dummy {
                f64::NAN
            } else {
                5.0 + b.dot(p)
            }
        })
        .collect();
    for target in [[0, 0, 0], [1, -1, 0], [0, 1, 1]] {
        let i = index_of(&idx, target);
        let nb = neighbours(i, &pos, 2.1 * L0);
        assert!(nb.iter().any(|&j| kind[j as usize] == Kind::Dummy) || target[2] > 0);
        let g = iribe_nakaza2010::gradient(i, &nb, &cloud, &phi, &lc);
        let e = (g - b).norm() / b.norm();
        assert!(e < 1e-10, "{target:?}: relative error {e:e}, g = {g}");
    }
}

/// The collision model's two distances: at 0.85 l0 a fluid particle moving towards a wall
/// particle at 1 m/s bounces off it (an infinite mass: the approach speed becomes −e),
/// while the same approach to a fluid particle is left alone (0.85 > 0.8 l0).
#[test]
fn collision_distance_for_walls_is_separate_from_fluid_pairs() {
    use nureru::operators::collision::Collision;
    let model = Collision {
        distance: 0.8 * L0,
        wall_distance: 0.9 * L0,
        restitution: 0.2,
    };
    let pos = [Vec3::zeros(), Vec3::new(0.0, 0.0, -0.85 * L0)];
    let vel = [Vec3::new(0.0, 0.0, -1.0), Vec3::zeros()];
    let du_wall = model.velocity_change(0, &[1], &pos, &vel, &[Kind::Fluid, Kind::Wall]);
    assert!(
        (du_wall - Vec3::new(0.0, 0.0, 1.2)).norm() < 1e-12,
        "{du_wall:?}"
    );
    let du_fluid = model.velocity_change(0, &[1], &pos, &vel, &[Kind::Fluid, Kind::Fluid]);
    assert_eq!(du_fluid, Vec3::zeros());
    // Moving apart: no collision whatever the distance.
    let away = [Vec3::new(0.0, 0.0, 1.0), Vec3::zeros()];
    let du_away = model.velocity_change(0, &[1], &pos, &away, &[Kind::Fluid, Kind::Wall]);
    assert_eq!(du_away, Vec3::zeros());
}
