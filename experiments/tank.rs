//! Diagnostic: how close a tank comes to hydrostatic balance. Runs a scenario (default
//! `hydrostatic`) and prints, every `EVERY` steps, the least-squares slope of the pressure
//! against depth over the particles below the surface layer (relative to ρg), the rms
//! deviation from that line in the mid-depth layer (% of ρgH), and the kinetic energy.
//! `cargo run --release --example tank -- SCENARIO STEPS EVERY [key=value ...]`.
use nureru::measure::hydrostatic_line;
use nureru::scenario::builtin;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let sc = builtin::load(&a[1], &a[4..]).expect("scenario");
    let steps: u64 = a[2].parse().unwrap();
    let every: u64 = a[3].parse().unwrap();
    let (rho, g) = (sc.liquid().density, -sc.numerics.gravity[2]);
    let l0 = sc.numerics.l0;
    let mut sim = nureru::run::simulation(&sc).expect("build");
    for s in 0..steps {
        if let Err(e) = sim.step() {
            println!("error at step {}: {e}", s + 1);
            break;
        }
        if (s + 1) % every == 0 {
            let nf = sim.particles.n_fluid();
            let z: Vec<f64> = (0..nf).map(|i| sim.particles.pos[i].z).collect();
            let line = hydrostatic_line(&z, &sim.particles.press[..nf], l0);
            let (slope, rms, h) = (line.slope, line.mid_rms, line.depth);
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
