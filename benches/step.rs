//! Criterion benchmarks: neighbour search, PPE assembly, PPE solve and a full time step on (a)
//! `dam-break-3d` (47,502 particles, the reference code's layout) and (b) `droplet-paper`
//! (2,222 fluid + 40,000 wall/dummy).
//! After each group the mean split of a step (neighbours / explicit / PPE assembly / PPE
//! solve / correction) and the PCG iterations are printed. `frames` times the write of one
//! frame of the paper's glass drop, uncompressed (the default) and at zlib level 1.

use criterion::{Criterion, criterion_group, criterion_main};
use nureru::pressure::pcg;
use nureru::scenario::builtin;
use nureru::step::{Simulation, StepStats};
use std::time::Duration;

fn case(name: &str, overrides: &[&str]) -> Simulation {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let sc = builtin::load(name, &o).expect("scenario");
    let mut sim = nureru::run::simulation(&sc).expect("geometry");
    // A few steps so that the pressure field (warm start) is developed.
    for _ in 0..5 {
        sim.step().expect("stable warm-up");
    }
    sim
}

fn report(label: &str, stats: &[StepStats]) {
    if stats.is_empty() {
        return; // the group was filtered out on the command line
    }
    let n = stats.len().max(1) as f64;
    let mean = |f: fn(&StepStats) -> f64| stats.iter().map(f).sum::<f64>() / n;
    println!(
        "{label}: neighbours {:.2} ms, explicit {:.2} ms (surface model {:.2} ms), assembly {:.2} ms, solve {:.2} ms ({:.1} iterations, {:.0} rows, {:.0} nnz), correction {:.2} ms",
        mean(|s| s.neighbours_ms),
        mean(|s| s.explicit_ms),
        mean(|s| s.surface_ms),
        mean(|s| s.assembly_ms),
        mean(|s| s.solve_ms),
        mean(|s| s.ppe_iterations as f64),
        mean(|s| s.ppe_rows as f64),
        mean(|s| s.ppe_nnz as f64),
        mean(|s| s.correction_ms),
    );
}

fn bench_case(c: &mut Criterion, label: &str, name: &str, overrides: &[&str]) {
    let mut sim = case(name, overrides);
    println!(
        "{label}: {} fluid, {} particles in all",
        sim.particles.n_fluid(),
        sim.particles.len()
    );
    let mut g = c.benchmark_group(label);
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    // A step that only filters the Verlet candidates, and one that needs the cell search.
    g.bench_function("neighbours", |b| b.iter(|| sim.search_neighbours()));
    g.bench_function("neighbour_cell_search", |b| {
        b.iter(|| {
            sim.rebuild_neighbours();
            sim.search_neighbours()
        })
    });
    let mut stats = Vec::new();
    g.bench_function("step", |b| {
        b.iter(|| stats.push(sim.step().expect("stable")))
    });
    // Assembly and solve of one fixed system (the simulation is mid-step afterwards).
    let inputs = sim.prepare_ppe();
    g.bench_function("ppe_assembly", |b| b.iter(|| sim.assemble_only(&inputs)));
    let sys = sim.assemble_only(&inputs);
    let p = sim.settings.pressure.clone();
    g.bench_function("ppe_solve", |b| {
        b.iter(|| {
            let mut x = sys.x0.clone();
            pcg::solve(&sys.a, &sys.b, &mut x, p.tolerance, p.max_iterations)
        })
    });
    // The same solve kept on one thread (same result): the baseline of the two halves.
    nureru::pressure::pcg_halves::set_split(false);
    g.bench_function("ppe_solve_one_thread", |b| {
        b.iter(|| {
            let mut x = sys.x0.clone();
            pcg::solve(&sys.a, &sys.b, &mut x, p.tolerance, p.max_iterations)
        })
    });
    nureru::pressure::pcg_halves::set_split(true);
    g.finish();
    report(label, &stats);
}

/// The paper's glass drop (4.1, l0 = 0.1 mm) with each wetting model: the per-step cost the
/// wetting issue asks for (paper: 171 ms proposed vs 92 ms Kondo on a GPU). The drop is
/// advanced past its first impulsive steps before timing.
fn bench_wetting(c: &mut Criterion) {
    let mut g = c.benchmark_group("glass-paper");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    // `natsume-skin0` searches the cells every step (no Verlet candidates): the same-run
    // baseline of `numerics.neighbour_skin`. `adhesion-consistent` is the adhesion model on
    // the core its scenarios use (`adhesion-glass-coarse`).
    let consistent: &[&str] = &[
        "pressure.gradient_form=\"consistent\"",
        "pressure.clip_negative=false",
        "pressure.tolerance=1e-3",
    ];
    for (label, model, skin, core) in [
        ("kondo", "kondo", "0.4", &[][..]),
        ("adhesion", "adhesion", "0.4", &[][..]),
        ("adhesion-consistent", "adhesion", "0.4", consistent),
        ("natsume", "natsume", "0.4", &[][..]),
        ("natsume-skin0", "natsume", "0", &[][..]),
    ] {
        let m = format!("wetting.model=\"{model}\"");
        let s = format!("numerics.neighbour_skin={skin}");
        let mut set = vec![m.as_str(), s.as_str()];
        set.extend_from_slice(core);
        let start = || {
            let mut sim = case("glass", &set);
            for _ in 0..45 {
                sim.step().expect("stable warm-up");
            }
            sim
        };
        let mut sim = start();
        let mut stats = Vec::new();
        // The Kondo glass drop (30°) blows up after ~1,500 steps (docs/known-problems.md):
        // a diverged drop is started again (that one iteration is in criterion's sample, not
        // in the phase split printed below).
        g.bench_function(label, |b| {
            b.iter(|| match sim.step() {
                Ok(st) => stats.push(st),
                Err(_) => sim = start(),
            })
        });
        report(&format!("glass-paper/{label}"), &stats);
    }
    g.finish();
}

/// One `.vtu` frame of the paper's glass drop (2,222 particles: positions, velocity,
/// pressure, id) at `output.zlib_level` 0 (the default) and 1 (the default until 2026-12-21).
fn bench_frames(c: &mut Criterion) {
    use nureru::io::vtu::{Field, FieldData, write_vtu_with_level};
    let sim = case("glass", &[]);
    let nf = sim.particles.n_fluid();
    let p = &sim.particles;
    let pts: Vec<[f64; 3]> = p.pos[..nf].iter().map(|x| [x.x, x.y, x.z]).collect();
    let vel: Vec<[f64; 3]> = p.vel[..nf].iter().map(|x| [x.x, x.y, x.z]).collect();
    let id: Vec<i32> = p.id[..nf].iter().map(|&i| i as i32).collect();
    let fields = [
        Field {
            name: "velocity",
            data: FieldData::Vector(&vel),
        },
        Field {
            name: "pressure",
            data: FieldData::Scalar(&p.press[..nf]),
        },
        Field {
            name: "id",
            data: FieldData::Int(&id),
        },
    ];
    let dir = std::env::temp_dir().join(format!("nureru-bench-frames-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let mut g = c.benchmark_group("frames");
    g.sample_size(20).measurement_time(Duration::from_secs(4));
    for level in [0u32, 1] {
        let path = dir.join(format!("glass_{level}.vtu"));
        g.bench_function(format!("glass-zlib{level}"), |b| {
            b.iter(|| write_vtu_with_level(&path, &pts, &fields, level).expect("write"))
        });
    }
    g.finish();
    std::fs::remove_dir_all(&dir).ok();
}

fn benches(c: &mut Criterion) {
    bench_frames(c);
    bench_wetting(c);
    // The same glass drop split into phases (natsume, from its initial hemisphere).
    bench_case(c, "glass-phases", "glass", &[]);
    bench_case(c, "droplet-paper", "droplet-paper", &[]);
    // The reference code's 3-D dam break: 9,826 fluid + 37,676 wall/dummy, dt = 1 ms.
    bench_case(c, "dam-break-3d", "dam-break-3d", &[]);
}

criterion_group!(step, benches);
criterion_main!(step);
