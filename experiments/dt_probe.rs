//! Diagnostic: which time-step limit does a run hit? Runs a scenario and prints, every
//! `EVERY` steps, the largest surface acceleration |F^surf/ρ| (and its particle's wetting
//! class), sqrt(l0 / a_max), the largest speed and its particle's velocity component along
//! the previous step's (a sign flip every step is the explicit-stiffness instability).
//! `cargo run --release --example dt_probe -- SCENARIO STEPS EVERY [key=value ...]`.
use nureru::scenario::builtin;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let sc = builtin::load(&a[1], &a[4..]).expect("scenario");
    let steps: u64 = a[2].parse().unwrap();
    let every: u64 = a[3].parse().unwrap();
    let mut sim = nureru::run::simulation(&sc).expect("build");
    let l0 = sim.radii.l0;
    let dt = sim.settings.dt;
    let mut a_run_max = 0.0f64;
    let mut prev_v: Option<(usize, nureru::particles::Vec3)> = None;
    println!("dt = {dt:e} s, l0 = {l0:e} m");
    for s in 0..steps {
        let r = sim.step();
        let nf = sim.particles.n_fluid();
        let acc = &sim.surface.accel;
        let (ia, amax) = acc
            .iter()
            .enumerate()
            .map(|(i, a)| (i, a.norm()))
            .fold((0, 0.0), |m, x| if x.1 > m.1 { x } else { m });
        a_run_max = a_run_max.max(amax);
        let (iv, vmax) = (0..nf)
            .map(|i| (i, sim.particles.vel[i].norm()))
            .fold((0, 0.0), |m, x| if x.1 > m.1 { x } else { m });
        let v = sim.particles.vel[iv];
        let flip = match prev_v {
            Some((j, pv)) if j == iv && pv.norm() > 0.0 => v.dot(&pv) / (v.norm() * pv.norm()),
            _ => f64::NAN,
        };
        prev_v = Some((iv, v));
        let bad = r.is_err();
        if (s + 1) % every == 0 || bad {
            let class = sim.surface.class.get(ia).map_or(-1, |c| c.code());
            println!(
                "step {:5} a_max {:10.1} m/s2 (class {class}) sqrt(l0/a) {:.3e} s  dt*sqrt(a/l0) {:.3}  v_max {:.4} m/s  cos(v,v_prev) {flip:+.2}",
                s + 1,
                amax,
                (l0 / amax).sqrt(),
                dt * (amax / l0).sqrt(),
                vmax,
            );
        }
        if let Err(e) = r {
            println!("error {e}");
            break;
        }
    }
    println!(
        "run max a = {a_run_max:.1} m/s2, sqrt(l0/a) = {:.3e} s, dt sqrt(a/l0) = {:.3}",
        (l0 / a_run_max).sqrt(),
        dt * (a_run_max / l0).sqrt()
    );
}
