//! Diagnostic: how close a tank comes to hydrostatic balance. Runs a scenario (default
//! `hydrostatic`) and prints, every `EVERY` steps, the least-squares slope of the pressure
//! against depth over the particles below the surface layer (relative to ρg), the rms
//! deviation from that line in the mid-depth layer (% of ρgH), and the kinetic energy.
//! `cargo run --release --example tank -- SCENARIO STEPS EVERY [key=value ...]`.
use nureru::scenario::builtin;
use nureru::step::Simulation;

/// (slope, mid-depth rms, depth H) of the line P = a + b·depth through z, p.
fn fit(z: &[f64], p: &[f64], l0: f64) -> (f64, f64, f64) {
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
    (slope, rms, h)
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let sc = builtin::load(&a[1], &a[4..]).expect("scenario");
    let steps: u64 = a[2].parse().unwrap();
    let every: u64 = a[3].parse().unwrap();
    let (rho, g) = (sc.liquid().density, -sc.numerics.gravity[2]);
    let l0 = sc.numerics.l0;
    let mut sim = Simulation::new(sc).expect("build");
    for s in 0..steps {
        if let Err(e) = sim.step() {
            println!("error at step {}: {e}", s + 1);
            break;
        }
        if (s + 1) % every == 0 {
            let nf = sim.particles.n_fluid();
            let z: Vec<f64> = (0..nf).map(|i| sim.particles.pos[i].z).collect();
            let (slope, rms, h) = fit(&z, &sim.particles.press[..nf], l0);
            let ke: f64 = (0..nf)
                .map(|i| 0.5 * rho * l0.powi(3) * sim.particles.vel[i].norm_squared())
                .sum();
            println!(
                "step {:5} slope {:+.2} % noise {:.2} % rho g H  KE {ke:.2e} J",
                s + 1,
                (slope / (rho * g) - 1.0) * 100.0,
                rms / (rho * g * h) * 100.0
            );
        }
    }
}
