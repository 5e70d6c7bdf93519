//! Diagnostic: does eq. (37) see the curvature of a static lattice spheroid? Prints the mean
//! normal push F^surf·n^in (times l0, as a pressure, γ = 1, l0 = 1) of the surface particles
//! at the poles and at the equator against the analytic mean curvature γκ.
//! `cargo run --release --example ellipsoid`
use nureru::models::surface_tension::natsume2022::NatsumeParams;
use nureru::models::surface_tension::natsume2022::static_liquid_forces;
use nureru::particles::Vec3;

fn main() {
    let l0 = 1.0;
    // The default `[wetting]` detection parameters (r_e^st = 3.1 l0, η = 0.2, ...).
    let cl = NatsumeParams::default().classifier(l0);
    {
        let smooth = true;
        for q in [1.0, 1.1, 1.2, 1.3, 0.8] {
            let a = 10.0 * f64::powf(q, -1.0 / 3.0);
            let c = 10.0 * f64::powf(q, 2.0 / 3.0);
            let n = 16i64;
            let mut pos = Vec::new();
            for k in -n..=n {
                for j in -n..=n {
                    for i in -n..=n {
                        let p = Vec3::new(i as f64, j as f64, k as f64);
                        if (p.x * p.x + p.y * p.y) / (a * a) + p.z * p.z / (c * c) < 1.0 {
                            pos.push(p);
                        }
                    }
                }
            }
            let (f, locals) = static_liquid_forces(&pos, &cl);
            let (mut pole, mut eq, mut np, mut ne, mut tot, mut nt) = (0.0, 0.0, 0, 0, 0.0, 0);
            let mut sq = 0.0;
            for i in 0..pos.len() {
                if !locals[i].class.is_surface() {
                    continue;
                }
                let push = f[i].dot(&locals[i].n_in()) * l0;
                tot += push;
                sq += push * push;
                nt += 1;
                let p = pos[i];
                let rho = (p.x * p.x + p.y * p.y).sqrt();
                if p.z.abs() > 0.75 * c && rho < 0.5 * a {
                    pole += push;
                    np += 1;
                } else if p.z.abs() < 0.2 * c {
                    eq += push;
                    ne += 1;
                }
            }
            let mean = tot / nt as f64;
            let sd = (sq / nt as f64 - mean * mean).sqrt();
            let kp = 2.0 * c / (a * a);
            let ke = 1.0 / a + a / (c * c);
            println!(
                "smooth {smooth} c/a {q:.1}: mean push {mean:.4} (sd {:.0} %, sphere 2/R = 0.2 needs k_cal), pole {:.4} ({np}), equator {:.4} ({ne}): pole/equator {:.3}, γκ pole/equator {:.3}",
                100.0 * sd / mean,
                pole / np as f64,
                eq / ne as f64,
                (pole / np as f64) / (eq / ne as f64),
                kp / ke
            );
        }
    }
}
