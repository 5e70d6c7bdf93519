//! Diagnostic: where the `adhesion` model's own energy has its minimum on static lattice
//! caps. For caps of 14–166° holding the volume of a hemisphere of radius R [l0] on a 1 + 3
//! layer plate, the pair potential's surface energy (the sum `AdhesionForce::energy`
//! computes, γ_l = l0 = 1)
//!
//!   E(θ) = Σ_i ½ C_ll Φ_b − Σ_{liquid pairs} C_ll φ − Σ_{liquid–solid pairs} C_ls φ,
//!
//! with C_ls / C_ll = W_a / (2 γ_l) and W_a = γ_l (1 + cos θ_Y). E is linear in W_a: a
//! cohesive part E_c (γ_l times every face of the liquid, A_lg + A_sl) less W_a A_sl,eff, so
//! each cap needs two lattice sums. Each cap is cut with its axis at 9 offsets over the
//! plate's cell (the terraces differ) and E / N^{2/3} averaged (N varies by ±3 % between
//! caps); the least-energy angle for each θ_Y is the vertex of a parabola through the mean
//! energies within 14° of their smallest. Where the virtual-work test (`cap_work`) reads the
//! forces' surface stress, this reads the energy the forces derive from.
//!
//! `cargo run --release --example cap_energy -- [R] [--areas]` (R = 10 l0 by default, the
//! paper's drop; 7 s; R = 14: 40 s). `--areas` also prints the lattice's effective areas over
//! the continuum cap's of volume N.
use nureru::models::surface_tension::kondo2007::{PotentialConstants, bulk_phi_sum, phi};
use nureru::models::surface_tension::virtual_work::lattice_cap_at;
use nureru::particles::Vec3;
use std::f64::consts::PI;

const RE: f64 = 3.1;

fn main() {
    let radius: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10.0);
    let areas = std::env::args().any(|a| a == "--areas");
    let c_ll = PotentialConstants::compute(1.0, RE).kondo_c_ll(1.0, 1.0);
    let phi_b = bulk_phi_sum(1.0, RE);
    println!("R = {radius} l0, C_ll = {c_ll:.5} gamma_l / l0^2, Phi_b = {phi_b:.4}");
    // (θ, mean E_c / N^{2/3}, mean A_sl,eff / N^{2/3}) of every cap angle.
    let mut caps = Vec::new();
    if areas {
        println!("theta  A_sl,eff/A_sl  A_lg,eff/A_lg  (axis at the origin)");
    }
    for t in (14..=166).step_by(2) {
        let theta = t as f64;
        let (mut e_c, mut a_sl) = (0.0, 0.0);
        for (k, (dx, dy)) in offsets().into_iter().enumerate() {
            let liquid = lattice_cap_at(theta, radius, (dx, dy));
            let (ll, ls) = sums(&liquid);
            let n = liquid.len() as f64;
            let (e, a) = (0.5 * c_ll * phi_b * n - c_ll * ll, c_ll * ls / 2.0);
            if areas && k == 0 {
                let (lg, sl) = cap_areas(n, theta.to_radians());
                println!("{theta:5.0} {:13.4} {:13.4}", a / sl, (e - a) / lg);
            }
            e_c += e / n.powf(2.0 / 3.0);
            a_sl += a / n.powf(2.0 / 3.0);
        }
        let m = offsets().len() as f64;
        caps.push((theta, e_c / m, a_sl / m));
    }
    let (mut worst, mut worst_end) = (0.0f64, 0.0f64);
    for young in (20..=160).step_by(10) {
        let y = young as f64;
        let w_a = 1.0 + y.to_radians().cos();
        let e: Vec<(f64, f64)> = caps.iter().map(|(t, ec, a)| (*t, ec - w_a * a)).collect();
        let least = e
            .iter()
            .copied()
            .fold((0.0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
        let fitted = vertex(e.iter().filter(|(t, _)| (t - least.0).abs() <= 14.0));
        let err = fitted - y;
        if (30..=150).contains(&young) {
            worst = worst.max(err.abs());
        } else {
            worst_end = worst_end.max(err.abs());
        }
        println!(
            "Young {y:5.1}: least-energy cap {:.0} deg, parabola {fitted:.1} deg ({err:+.1})",
            least.0
        );
    }
    println!("largest |error|: {worst:.1} deg over 30-150, {worst_end:.1} deg at 20 and 160");
}

/// Lateral offsets of the cap's axis over the plate's cell [l0].
fn offsets() -> Vec<(f64, f64)> {
    let q = [0.0, 0.25, 0.5];
    q.iter()
        .flat_map(|&x| q.iter().map(move |&y| (x, y)))
        .collect()
}

/// (Σ over liquid pairs of φ, Σ over liquid–plate pairs of φ) for `liquid` on the plate of
/// 1 + 3 layers z = −1 … −4 (brute force; l0 = 1).
fn sums(liquid: &[Vec3]) -> (f64, f64) {
    let mut ll = 0.0;
    for (a, p) in liquid.iter().enumerate() {
        for q in &liquid[a + 1..] {
            ll += phi((q - p).norm(), 1.0, RE);
        }
    }
    let r = RE.ceil() as i64;
    let mut ls = 0.0;
    for p in liquid.iter().filter(|p| p.z < RE) {
        let (x0, y0) = (p.x.round() as i64, p.y.round() as i64);
        for k in 1..=4 {
            for j in y0 - r..=y0 + r {
                for i in x0 - r..=x0 + r {
                    ls += phi(
                        (Vec3::new(i as f64, j as f64, -(k as f64)) - p).norm(),
                        1.0,
                        RE,
                    );
                }
            }
        }
    }
    (ll, ls)
}

/// Abscissa of the vertex of the least-squares parabola through `points`.
fn vertex<'a>(points: impl Iterator<Item = &'a (f64, f64)>) -> f64 {
    // Normal equations of e = c0 + c1 t + c2 t² (t centred for conditioning).
    let pts: Vec<(f64, f64)> = points.copied().collect();
    let t0 = pts.iter().map(|p| p.0).sum::<f64>() / pts.len() as f64;
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    let mut v = nalgebra::Vector3::<f64>::zeros();
    for (t, e) in &pts {
        let b = nalgebra::Vector3::new(1.0, t - t0, (t - t0).powi(2));
        m += b * b.transpose();
        v += b * *e;
    }
    let c = m.lu().solve(&v).unwrap_or_default();
    if c[2] > 0.0 {
        t0 - c[1] / (2.0 * c[2])
    } else {
        f64::NAN
    }
}

/// (A_lg, A_sl) of the spherical cap of volume `v` and contact angle `t` [rad].
fn cap_areas(v: f64, t: f64) -> (f64, f64) {
    let r = nureru::cap::cap_radius(v, t);
    (
        2.0 * PI * r * r * (1.0 - t.cos()),
        PI * r * r * t.sin().powi(2),
    )
}
