//! Hydrostatic 3-D tank (8,000 fluid particles): after settling, the pressure grows linearly
//! with depth at slope ρg (±3 %) and the pressure noise at mid-depth is ≤ 5 % of ρgH.

use nureru::particles::Kind;
use nureru::scenario::builtin;
use nureru::step::Simulation;

/// Least-squares line P = a + b·depth through interior particles (below the surface layer),
/// and the RMS deviation from it of the particles in the mid-depth layer.
fn fit(z: &[f64], p: &[f64], l0: f64) -> (f64, f64, usize, f64) {
    let z_top = z.iter().cloned().fold(f64::MIN, f64::max);
    let z_bot = z.iter().cloned().fold(f64::MAX, f64::min);
    let h = z_top - z_bot + l0;
    let pts: Vec<(f64, f64)> = z
        .iter()
        .zip(p)
        .filter(|(zi, _)| **zi < z_top - 1.5 * l0)
        .map(|(zi, pi)| (z_top - zi, *pi))
        .collect();
    let n = pts.len() as f64;
    let mx = pts.iter().map(|q| q.0).sum::<f64>() / n;
    let my = pts.iter().map(|q| q.1).sum::<f64>() / n;
    let sxy: f64 = pts.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|q| (q.0 - mx).powi(2)).sum();
    let slope = sxy / sxx;
    let icpt = my - slope * mx;
    let mid: Vec<f64> = pts
        .iter()
        .filter(|q| (q.0 - 0.5 * h).abs() < 0.5 * l0 + 1e-12)
        .map(|q| q.1 - (icpt + slope * q.0))
        .collect();
    let rms = (mid.iter().map(|d| d * d).sum::<f64>() / mid.len().max(1) as f64).sqrt();
    (slope, rms, mid.len(), h)
}

#[test]
fn hydrostatic_pressure_slope_and_noise() {
    let sc = builtin::load("hydrostatic", &[]).expect("built-in scenario");
    let (rho, g) = (sc.liquid().density, -sc.numerics.gravity[2]);
    let l0 = sc.numerics.l0;
    let mut sim = Simulation::new(sc).expect("geometry");
    assert_eq!(sim.particles.n_fluid(), 8000);
    let steps = sim.scenario.total_steps();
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
