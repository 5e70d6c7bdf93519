//! Free-surface detection on cubic-lattice configurations (docs/method.md §7, §11.3, §3):
//! smallest eigenvalue of the moment matrix M (eq. 24, all neighbours, re = 2.1 l0) and
//! Marrone's umbrella test (L11') with h = 1.05 l0 and h = l0.

use nureru::free_surface::DirichletTest;
use nureru::free_surface::marrone2010::{Normal, is_surface, normal, umbrella_is_empty};
use nureru::kernel::LatticeConstants;
use nureru::operators::{Among, Cloud, min_eigenvalue, moment_matrix};
use nureru::particles::{Kind, Vec3};

const L0: f64 = 1.0e-4;
const RE: f64 = 2.1 * L0;

/// A lattice configuration: the points `L0·(i, j, k)` with |i|, |j|, |k| ≤ 5 that satisfy
/// the half-space conditions (`x ≤ 0`, `y ≤ 0`, `z ≤ 0` for the truncated axes).
struct Config {
    pos: Vec<Vec3>,
    idx: Vec<[i64; 3]>,
    kind: Vec<Kind>,
}

impl Config {
    /// `cut[a]`: the solid (liquid) occupies only `index[a] ≤ 0` on axis a.
    fn new(cut: [bool; 3]) -> Self {
        let (mut pos, mut idx) = (Vec::new(), Vec::new());
        let hi = |a: usize| if cut[a] { 0 } else { 5 };
        for k in -5..=hi(2) {
            for j in -5..=hi(1) {
                for i in -5..=hi(0) {
                    pos.push(Vec3::new(i as f64, j as f64, k as f64) * L0);
                    idx.push([i, j, k]);
                }
            }
        }
        let kind = vec![Kind::Fluid; pos.len()];
        Config { pos, idx, kind }
    }

    fn at(&self, target: [i64; 3]) -> usize {
        self.idx
            .iter()
            .position(|&k| k == target)
            .expect("point in the configuration")
    }

    fn cloud(&self) -> Cloud<'_> {
        Cloud {
            pos: &self.pos,
            kind: &self.kind,
        }
    }

    /// All j != i within re, brute force.
    fn nbrs(&self, i: usize) -> Vec<u32> {
        (0..self.pos.len())
            .filter(|&j| j != i && (self.pos[j] - self.pos[i]).norm() < RE)
            .map(|j| j as u32)
            .collect()
    }

    fn lambda_min(&self, at: [i64; 3]) -> f64 {
        let lc = LatticeConstants::compute(L0, RE);
        let i = self.at(at);
        let m = moment_matrix(i, &self.nbrs(i), &self.cloud(), Among::All, &lc);
        min_eigenvalue(&m)
    }

    fn surface(&self, at: [i64; 3], h: f64) -> bool {
        let lc = LatticeConstants::compute(L0, RE);
        let i = self.at(at);
        is_surface(i, &self.nbrs(i), &self.cloud(), &lc, h, Among::All)
    }
}

const BULK: [bool; 3] = [false, false, false];
const FLAT: [bool; 3] = [false, false, true];
const EDGE: [bool; 3] = [true, false, true];
const CORNER: [bool; 3] = [true, true, true];

#[test]
fn smallest_eigenvalue_of_m_matches_method_12_2() {
    let cases: [(&str, [bool; 3], [i64; 3], f64); 5] = [
        ("bulk", BULK, [0, 0, 0], 1.000),
        ("flat surface", FLAT, [0, 0, 0], 0.500),
        ("one layer below", FLAT, [0, 0, -1], 0.998),
        ("edge (90° wedge)", EDGE, [0, 0, 0], 0.361),
        ("corner", CORNER, [0, 0, 0], 0.311),
    ];
    for (name, cut, at, want) in cases {
        let got = Config::new(cut).lambda_min(at);
        assert!(
            (got - want).abs() < 1e-3,
            "{name}: λ_min = {got:.6}, expected {want}"
        );
    }
}

#[test]
fn bulk_moment_matrix_is_identity_and_edge_value_is_0_3610() {
    let lc = LatticeConstants::compute(L0, RE);
    let c = Config::new(BULK);
    let i = c.at([0, 0, 0]);
    let m = moment_matrix(i, &c.nbrs(i), &c.cloud(), Among::All, &lc);
    assert!(
        (m - nalgebra::Matrix3::identity()).norm() < 1e-12,
        "M = {m}"
    );
    // docs/method.md §11.3 unit test: the edge gives 0.3610 (tau = 0 case of the Jacobi sweep).
    let edge = Config::new(EDGE).lambda_min([0, 0, 0]);
    assert!((edge - 0.3610).abs() < 1e-4, "{edge}");
}

#[test]
fn marrone_flags_surface_edge_corner_and_next_to_edge() {
    for h in [1.05 * L0, L0] {
        let flat = Config::new(FLAT);
        let edge = Config::new(EDGE);
        let corner = Config::new(CORNER);
        assert!(flat.surface([0, 0, 0], h), "flat surface, h = {h}");
        assert!(edge.surface([0, 0, 0], h), "edge, h = {h}");
        assert!(corner.surface([0, 0, 0], h), "corner, h = {h}");
        // On the top face (z = 0), one step in from the edge at x = 0.
        assert!(edge.surface([-1, 0, 0], h), "next to the edge, h = {h}");
        // Same on the side face (x = 0), one step down from the edge.
        assert!(
            edge.surface([0, 0, -1], h),
            "next to the edge (side), h = {h}"
        );
    }
}

#[test]
fn marrone_does_not_flag_interior_particles() {
    for h in [1.05 * L0, L0] {
        let flat = Config::new(FLAT);
        assert!(!flat.surface([0, 0, -1], h), "one layer below, h = {h}");
        assert!(!flat.surface([0, 0, -2], h), "two layers below, h = {h}");
        let bulk = Config::new(BULK);
        assert!(!bulk.surface([0, 0, 0], h), "bulk, h = {h}");
    }
}

#[test]
fn normals_point_outward() {
    let lc = LatticeConstants::compute(L0, RE);
    let check = |cut: [bool; 3], at: [i64; 3], want: Vec3| {
        let c = Config::new(cut);
        let i = c.at(at);
        match normal(i, &c.nbrs(i), &c.cloud(), &lc) {
            Normal::Unit(n) => assert!(
                (n - want.normalize()).norm() < 1e-9,
                "{at:?}: n = {n}, expected {}",
                want.normalize()
            ),
            other => panic!("{at:?}: {other:?}"),
        }
    };
    check(FLAT, [0, 0, 0], Vec3::z());
    check(FLAT, [0, 0, -1], Vec3::z());
    check(EDGE, [0, 0, 0], Vec3::new(1.0, 0.0, 1.0));
    check(CORNER, [0, 0, 0], Vec3::new(1.0, 1.0, 1.0));
    // The bulk has no normal.
    let b = Config::new(BULK);
    let i = b.at([0, 0, 0]);
    assert_eq!(normal(i, &b.nbrs(i), &b.cloud(), &lc), Normal::Symmetric);
}

#[test]
fn umbrella_with_a_wrong_normal_is_not_empty() {
    // On the flat surface the umbrella about +z is empty, about -z (into the liquid) not.
    let c = Config::new(FLAT);
    let i = c.at([0, 0, 0]);
    let nb = c.nbrs(i);
    assert!(umbrella_is_empty(
        i,
        &Vec3::z(),
        &nb,
        &c.cloud(),
        1.05 * L0,
        Among::All
    ));
    assert!(!umbrella_is_empty(
        i,
        &-Vec3::z(),
        &nb,
        &c.cloud(),
        1.05 * L0,
        Among::All
    ));
    assert!(!umbrella_is_empty(
        i,
        &Vec3::x(),
        &nb,
        &c.cloud(),
        1.05 * L0,
        Among::All
    ));
}

#[test]
fn isolated_particle_is_surface() {
    let lc = LatticeConstants::compute(L0, RE);
    let pos = vec![Vec3::new(1.0, 2.0, 3.0) * L0];
    let kind = vec![Kind::Fluid];
    let cloud = Cloud {
        pos: &pos,
        kind: &kind,
    };
    assert_eq!(normal(0, &[], &cloud, &lc), Normal::Singular);
    assert!(is_surface(0, &[], &cloud, &lc, 1.05 * L0, Among::All));
    assert!(is_surface(0, &[], &cloud, &lc, L0, Among::All));
    // And as a Dirichlet particle (n* = 0 < β n0).
    let test = DirichletTest {
        beta: 0.97,
        marrone: true,
        beta_low: 0.0,
        h: 1.05 * L0,
    };
    assert!(test.is_dirichlet(0, 0.0, &[], &cloud, &lc, &lc));
}

#[test]
fn dirichlet_combines_number_density_and_marrone() {
    let lc = LatticeConstants::compute(L0, RE);
    let test = DirichletTest {
        beta: 0.97,
        marrone: true,
        beta_low: 0.0,
        h: 1.05 * L0,
    };
    let flat = Config::new(FLAT);
    let n_of = |c: &Config, at: [i64; 3]| {
        let i = c.at(at);
        let nb = c.nbrs(i);
        let n: f64 = nb
            .iter()
            .map(|&j| nureru::kernel::weight((c.pos[j as usize] - c.pos[i]).norm(), RE))
            .sum();
        (i, nb, n)
    };
    let (i, nb, n) = n_of(&flat, [0, 0, 0]);
    assert!(test.is_dirichlet(i, n, &nb, &flat.cloud(), &lc, &lc));
    let (i, nb, n) = n_of(&flat, [0, 0, -1]);
    assert!(!test.is_dirichlet(i, n, &nb, &flat.cloud(), &lc, &lc));
    // A surface particle that is compressed (n* ≥ β n0) is not Dirichlet.
    let (i, nb, _) = n_of(&flat, [0, 0, 0]);
    assert!(!test.is_dirichlet(i, lc.n0, &nb, &flat.cloud(), &lc, &lc));
}

#[test]
fn liquid_on_a_solid_is_not_free_surface() {
    // Liquid above z = 0, one wall layer at z = -1 and dummies below (docs/method.md §11.3: the
    // free surface is the liquid–gas interface only, all neighbours count).
    let mut c = Config::new(BULK);
    for (k, idx) in c.kind.iter_mut().zip(&c.idx) {
        *k = match idx[2] {
            z if z >= 0 => Kind::Fluid,
            -1 => Kind::Wall,
            _ => Kind::Dummy,
        };
    }
    let lm = c.lambda_min([0, 0, 0]);
    assert!((lm - 1.0).abs() < 1e-12, "{lm}");
    for h in [1.05 * L0, L0] {
        assert!(!c.surface([0, 0, 0], h));
    }
}
