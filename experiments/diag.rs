//! Diagnostic: run a scenario and print, every N steps, speed statistics by wetting class
//! and the θ/2 contact angle. `cargo run --release --example diag -- FILE STEPS EVERY`.
use nureru::scenario::builtin;
use nureru::step::Simulation;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let sc = builtin::load(&a[1], &a[4..]).expect("scenario");
    let steps: u64 = a[2].parse().unwrap();
    let every: u64 = a[3].parse().unwrap();
    let mut sim = nureru::run::simulation(&sc).expect("build");
    let l0 = sim.radii.l0;
    let nf = sim.particles.n_fluid();
    let wall_top = (nf..sim.particles.len())
        .filter(|&i| sim.particles.kind[i] == nureru::particles::Kind::Wall)
        .map(|i| sim.particles.pos[i].z)
        .fold(f64::MIN, f64::max);
    let prof = std::env::var("PROFILE").is_ok();
    for s in 0..steps {
        if let Err(e) = sim.step() {
            println!("error {e}");
            break;
        }
        if (s + 1) % every == 0 {
            let nf = sim.particles.n_fluid();
            let mut sum = [0.0f64; 4];
            let mut cnt = [0usize; 4];
            let mut mx = [0.0f64; 4];
            for i in 0..nf {
                let c = sim.surface.class.get(i).map_or(0, |c| c.code() as usize);
                let u = sim.particles.vel[i].norm();
                sum[c] += u;
                cnt[c] += 1;
                mx[c] = mx[c].max(u);
            }
            let body: Vec<_> = (0..nf)
                .filter(|&i| sim.number_density[i] > 0.4)
                .map(|i| sim.particles.pos[i])
                .collect();
            let th = nureru::measure::contact_angle_half_deg(&body, wall_top, l0);
            let zmax = body.iter().map(|p| p.z).fold(f64::MIN, f64::max);
            print!(
                "t={:.4} th={:.1} h={:.2}l0 ",
                sim.time,
                th.unwrap_or(f64::NAN),
                (zmax - wall_top) / l0
            );
            for (k, n) in ["bulk", "tgt", "inner", "outer"].iter().enumerate() {
                print!(
                    "{n}:{} {:.3}/{:.3} ",
                    cnt[k],
                    sum[k] / cnt[k].max(1) as f64,
                    mx[k]
                );
            }
            let c: nureru::particles::Vec3 = sim.particles.pos[..nf]
                .iter()
                .sum::<nureru::particles::Vec3>()
                / nf as f64;
            let core: Vec<f64> = (0..nf)
                .filter(|&i| (sim.particles.pos[i] - c).norm() < 5.0 * l0)
                .map(|i| sim.particles.press[i])
                .collect();
            let pc = core.iter().sum::<f64>() / core.len().max(1) as f64;
            let pmax = sim.particles.press[..nf]
                .iter()
                .cloned()
                .fold(0.0f64, f64::max);
            println!(
                "clamp {} pmax {pmax:.1} p_core {:.1} Pa",
                sim.surface.clamped, pc
            );
            if prof {
                profile(&sim);
            }
        }
    }
}

/// Radial profile of a free drop: mean pressure, Dirichlet and ST-surface fractions, radial velocity.
#[allow(dead_code)]
pub fn profile(sim: &Simulation) {
    let nf = sim.particles.n_fluid();
    let l0 = sim.radii.l0;
    let c: nureru::particles::Vec3 = sim.particles.pos[..nf]
        .iter()
        .sum::<nureru::particles::Vec3>()
        / nf as f64;
    let mut b = vec![(0usize, 0.0f64, 0usize, 0usize, 0.0f64); 14];
    for i in 0..nf {
        let r = sim.particles.pos[i] - c;
        let k = ((r.norm() / l0) as usize).min(13);
        b[k].0 += 1;
        b[k].1 += sim.particles.press[i];
        b[k].2 += sim.free_surface[i] as usize;
        b[k].3 += sim.surface.class.get(i).is_some_and(|c| c.is_surface()) as usize;
        b[k].4 += sim.particles.vel[i].dot(&r) / r.norm().max(1e-12);
    }
    for (k, v) in b.iter().enumerate() {
        if v.0 > 0 {
            let n = v.0 as f64;
            println!(
                "r {k:2} n {:5} P {:7.1} dir {:.2} st {:.2} ur {:+.4}",
                v.0,
                v.1 / n,
                v.2 as f64 / n,
                v.3 as f64 / n,
                v.4 / n
            );
        }
    }
}
