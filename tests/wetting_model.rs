//! The `natsume` wetting model's pieces on perfect lattices (docs/method.md §11).

use nureru::kernel::LatticeConstants;
use nureru::models::surface_tension::classify::{Classifier, Local, WetClass};
use nureru::models::surface_tension::kondo2007::PotentialConstants;
use nureru::models::surface_tension::natsume2022::{
    Energies, NatsumeForce, calibration_factor, heaviside,
};
use nureru::operators::Cloud;
use nureru::particles::{Kind, Vec3};

const L0: f64 = 1e-4;

fn classifier(l0: f64) -> Classifier {
    Classifier {
        l0,
        re_st: 3.1 * l0,
        alpha0: PotentialConstants::compute(l0, 3.1 * l0).alpha0,
        eta: 0.2,
        beta1: 0.2,
        beta2: 0.8,
        marrone_h: 1.05 * l0,
        r_wn: 3.1 * l0,
        r_pin: 3.1 * l0,
    }
}

/// Brute-force neighbour lists within `re` (self excluded).
fn lists(pos: &[Vec3], re: f64) -> Vec<Vec<u32>> {
    (0..pos.len())
        .map(|i| {
            (0..pos.len() as u32)
                .filter(|&j| j as usize != i && (pos[j as usize] - pos[i]).norm() <= re + 1e-12)
                .collect()
        })
        .collect()
}

/// Classification of the first `nf` particles (fluid first).
fn classify(pos: &[Vec3], kind: &[Kind], nf: usize) -> (Vec<Local>, Vec<Vec<u32>>) {
    let (all, near) = (lists(pos, 3.1 * L0), lists(pos, 2.1 * L0));
    let c = Cloud { pos, kind };
    let grad = LatticeConstants::compute(L0, 2.1 * L0);
    let locals = classifier(L0).classify_all(nf, |i| &all[i], |i| &near[i], &c, &grad);
    (locals, all)
}

#[test]
fn calibration_factor_is_a_lattice_number() {
    let k = calibration_factor(&classifier(1e-4));
    let k2 = calibration_factor(&classifier(2e-4));
    assert!(
        (k - k2).abs() < 1e-9,
        "k_cal must not depend on l0: {k} vs {k2}"
    );
    // docs/method.md §11.6: the model's effective γ is (0.75–1.05) γ_l on R = 10 l0
    // (measured 1.2086).
    assert!((1.0 / 1.05..=1.0 / 0.75).contains(&k), "k_cal {k}");
}

#[test]
fn heaviside_matches_the_table_of_method_7_5() {
    for (x, h) in [
        (0.0, 1.0),
        (0.1, 0.985),
        (0.1875, 0.909),
        (0.25, 0.804),
        (0.375, 0.5),
        (0.5, 0.196),
        (0.5625, 0.091),
        (0.65, 0.015),
        (0.75, 0.0),
        (0.9, 0.0),
    ] {
        let v = heaviside(x, 0.75);
        assert!((v - h).abs() < 1.5e-3, "H({x}) = {v}, table {h}");
    }
}

/// docs/method.md §11.5: a flat liquid layer (8 layers on a 1 + 3 layer plate) gets no surface
/// force, and exactly its top layer is free surface (away from the lateral edges).
#[test]
fn flat_layer_is_neutral_and_only_its_top_layer_is_surface() {
    let n = 22i64;
    let mut pos = Vec::new();
    let mut kind = Vec::new();
    for k in 0..8 {
        for j in 0..n {
            for i in 0..n {
                pos.push(Vec3::new(i as f64, j as f64, k as f64) * L0);
                kind.push(Kind::Fluid);
            }
        }
    }
    let nf = pos.len();
    for k in 1..=4 {
        for j in -4..n + 4 {
            for i in -4..n + 4 {
                pos.push(Vec3::new(i as f64, j as f64, -k as f64) * L0);
                kind.push(if k == 1 { Kind::Wall } else { Kind::Dummy });
            }
        }
    }
    let (locals, all) = classify(&pos, &kind, nf);
    let model = NatsumeForce {
        classifier: classifier(L0),
        energies: Energies {
            gamma_l: 0.0728,
            gamma_s: 0.0760,
            gamma_sl: 0.01308,
        },
        k: 1.0 / (L0 * 7.1801),
        k_cal: 1.0,
        heaviside_width: 0.75,
        along_normal: false,
    };
    let c = Cloud {
        pos: &pos,
        kind: &kind,
    };
    let (f, _) = model.surface_forces(&locals, |i| &all[i], &c);
    let scale = 0.0728 / L0 / (L0 * L0); // γ/l0 per l0²: a force per volume of the order of γ/l0²
    let mut checked = 0;
    for i in 0..nf {
        let p = pos[i] / L0;
        let inside = |v: f64| v >= 7.0 && v <= (n - 8) as f64;
        if !(inside(p.x) && inside(p.y)) {
            continue;
        }
        let top = p.z.round() as i64 == 7;
        assert_eq!(
            locals[i].class.is_surface(),
            top,
            "particle at {p:?}: {:?}",
            locals[i].class
        );
        if top {
            assert_eq!(locals[i].class, WetClass::Outer);
        }
        assert!(
            f[i].norm() < 1e-9 * scale,
            "F^surf at {p:?} = {:e}",
            f[i].norm()
        );
        checked += 1;
    }
    assert_eq!(checked, 8 * 8 * 8);
}

/// docs/method.md §11.4: α/α0 at the 56 contact-line particles of the 2,222-particle
/// lattice hemisphere: mean 0.86 ± 0.02, each within 0.74–0.93.
#[test]
fn contact_line_alpha_of_the_paper_hemisphere() {
    let mut pos = Vec::new();
    for k in 0..=10i64 {
        for j in -10..=10i64 {
            for i in -10..=10i64 {
                if i * i + j * j + k * k < 100 {
                    pos.push((i, j, k));
                }
            }
        }
    }
    assert_eq!(pos.len(), 2222);
    let set: std::collections::HashSet<_> = pos.iter().copied().collect();
    let pts: Vec<Vec3> = pos
        .iter()
        .map(|&(i, j, k)| Vec3::new(i as f64, j as f64, k as f64) * L0)
        .collect();
    let cl = classifier(L0);
    let mut ratios = Vec::new();
    for (q, &(i, j, k)) in pos.iter().enumerate() {
        let edge = k == 0
            && [(1, 0), (-1, 0), (0, 1), (0, -1)]
                .iter()
                .any(|(di, dj)| !set.contains(&(i + di, j + dj, 0)));
        if !edge {
            continue;
        }
        let s: Vec3 = pts
            .iter()
            .filter(|p| (*p - pts[q]).norm() > 0.0)
            .map(|p| {
                let r = p - pts[q];
                let d = r.norm();
                r / d * nureru::models::surface_tension::kondo2007::g(d, L0, cl.re_st)
            })
            .sum();
        ratios.push(s.norm() / cl.alpha0);
    }
    assert_eq!(ratios.len(), 56);
    let mean = ratios.iter().sum::<f64>() / 56.0;
    assert!((mean - 0.86).abs() <= 0.02, "mean α/α0 {mean}");
    for r in &ratios {
        assert!((0.74..=0.93).contains(r), "α/α0 {r}");
    }
}

/// The surface acceleration the time step records (VTU field `surface_acceleration`) is the
/// one it applied: on a free lattice drop it is zero off the free surface, and on the
/// surface it points into the drop (surface tension pulls a convex surface inward).
#[test]
fn recorded_surface_acceleration_pulls_a_free_drop_inward() {
    let sc = nureru::calibrate::reference_scenario(6.0, 1, &[]).unwrap();
    let mut sim = nureru::run::simulation(&sc).unwrap();
    sim.step().expect("stable");
    let nf = sim.particles.n_fluid();
    let (acc, class) = (&sim.surface.accel, &sim.surface.class);
    assert_eq!(acc.len(), nf);
    let centre = sim.particles.pos[..nf].iter().sum::<Vec3>() / nf as f64;
    let (mut inward, mut total, mut surface) = (0.0, 0.0, 0);
    for i in 0..nf {
        if !class[i].is_surface() {
            assert_eq!(
                acc[i],
                Vec3::zeros(),
                "particle {i} of class {:?}",
                class[i]
            );
            continue;
        }
        let e = (centre - sim.particles.pos[i]).normalize();
        inward += acc[i].dot(&e);
        total += acc[i].norm();
        surface += 1;
    }
    println!(
        "{surface} surface particles, radial share {:.3}",
        inward / total
    );
    assert!(surface > 100, "{surface} surface particles");
    // Radial part at least 95 % of the magnitude summed over the surface: the force is
    // radial up to the lattice steps (measured 0.997 on this R = 6 l0 drop).
    assert!(inward > 0.95 * total, "inward {inward:.3e} of {total:.3e}");
}
