//! Hydrostatic 3-D tank (8,000 fluid particles): after settling, the pressure grows linearly
//! with depth at slope ρg (±3 %) and the pressure noise at mid-depth is ≤ 5 % of ρgH.

use nureru::measure::hydrostatic_line;
use nureru::particles::Kind;
use nureru::scenario::builtin;

/// The tank's hydrostatic line ([`hydrostatic_line`]) as (slope, mid rms, mid count, depth).
fn fit(z: &[f64], p: &[f64], l0: f64) -> (f64, f64, usize, f64) {
    let l = hydrostatic_line(z, p, l0);
    (l.slope, l.mid_rms, l.mid_count, l.depth)
}

#[test]
fn hydrostatic_pressure_slope_and_noise() {
    let sc = builtin::load("hydrostatic", &[]).expect("built-in scenario");
    let (rho, g) = (sc.liquid().density, -sc.numerics.gravity[2]);
    let l0 = sc.numerics.l0;
    let mut sim = nureru::run::simulation(&sc).expect("geometry");
    assert_eq!(sim.particles.n_fluid(), 8000);
    let steps = sc.total_steps();
    // Average the pressure of each particle over the last 20 % of the run.
    let avg_from = steps * 4 / 5;
    let nf = sim.particles.n_fluid();
    let mut p_sum = vec![0.0; nf];
    let mut z_sum = vec![0.0; nf];
    let mut samples = 0.0;
    for s in 0..steps {
        sim.step().expect("stable");
        if s >= avg_from {
            // Particles are re-sorted; accumulate by persistent id.
            for i in 0..nf {
                let id = sim.particles.id[i] as usize;
                p_sum[id] += sim.particles.press[i];
                z_sum[id] += sim.particles.pos[i].z;
            }
            samples += 1.0;
        }
    }
    assert_eq!(sim.particles.n_fluid(), nf, "no particle lost");
    assert!(sim.particles.kind[nf..].iter().all(|k| *k != Kind::Fluid));
    let p: Vec<f64> = p_sum.iter().map(|v| v / samples).collect();
    let z: Vec<f64> = z_sum.iter().map(|v| v / samples).collect();
    let (slope, rms_avg, _, h) = fit(&z, &p, l0);
    let rel = slope / (rho * g) - 1.0;
    // Noise of the instantaneous field of the last step (stricter than the averaged one).
    let zi: Vec<f64> = (0..nf).map(|i| sim.particles.pos[i].z).collect();
    let (slope_now, rms, n_mid, _) = fit(&zi, &sim.particles.press[..nf], l0);
    println!(
        "slope {slope:.2} Pa/m (time-averaged; last step {slope_now:.2}) vs rho g {:.2} ({:+.2} %); mid-depth noise {:.3e} Pa = {:.2} % of rho g H (last step, {n_mid} particles; time-averaged {:.2} %)",
        rho * g,
        rel * 100.0,
        rms,
        rms / (rho * g * h) * 100.0,
        rms_avg / (rho * g * h) * 100.0,
    );
    assert!(n_mid > 100);
    assert!(rel.abs() <= 0.03, "slope off by {:.2} %", rel * 100.0);
    assert!(rms <= 0.05 * rho * g * h, "noise {rms} Pa");
}
