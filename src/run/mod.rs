//! Running a scenario to the end with its outputs: frames (VTU + PVD), series.csv and
//! summary.json, progress, Ctrl-C and divergence handling.

pub mod energy;
pub mod equilibrium;
mod frames;
mod observe;
pub mod progress;
mod setup;
pub mod summary;
mod types;
pub use setup::simulation;

use crate::io;
use crate::measure;
use crate::particles::{Kind, Vec3};
use crate::scenario::{Scenario, WettingModel};
use crate::stability;
use crate::step::{SimError, Simulation};
use frames::Frames;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::atomic::Ordering;
use std::time::Instant;
use summary::{Counts, Series, Stat, Summary};
pub use types::{RunError, RunOptions, RunOutcome};

/// Set by the Ctrl-C handler; the set-up and the loop stop cleanly at the next check.
pub use crate::interrupt::INTERRUPTED;

/// The stability limits of a scenario ([`stability::limits`]) with the fluid's height along
/// gravity from the shapes' analytic extents plus one spacing: nothing is built.
pub fn stability_limits(sc: &Scenario) -> Vec<stability::Limit> {
    let g = Vec3::from(sc.numerics.gravity);
    let dir = if g.norm() > 0.0 {
        g.normalize()
    } else {
        Vec3::z()
    };
    let h = crate::geometry::fluid_extent_along(sc, &dir) + sc.numerics.l0;
    stability::limits(sc, h)
}

/// Prepare a simulation: check dt against the stability limits (from the scenario's
/// parameters alone, so an unstable dt is refused before anything is built), then build
/// and validate the geometry.
pub fn prepare(
    sc: Scenario,
    allow_unstable_dt: bool,
) -> Result<(Simulation, Vec<stability::Limit>), RunError> {
    let limits = stability_limits(&sc);
    stability::check(
        &sc,
        &limits,
        allow_unstable_dt || sc.numerics.allow_unstable_dt,
    )?;
    let sim = simulation(&sc).map_err(|(k, m)| {
        if k == crate::interrupt::KEY {
            RunError::Interrupted(m)
        } else {
            sc.error_at(&k, m).into()
        }
    })?;
    Ok((sim, limits))
}

pub(crate) fn write_err(path: &Path) -> impl FnOnce(std::io::Error) -> RunError + '_ {
    move |source| RunError::Write {
        path: path.to_path_buf(),
        source,
    }
}

/// Run a scenario with outputs.
pub fn run(mut sc: Scenario, opts: &RunOptions) -> Result<RunOutcome, RunError> {
    if let Some(s) = opts.steps {
        sc.numerics.steps = Some(s);
        sc.numerics.end_time = None;
    }
    if let Some(t) = opts.end_time {
        if !(t.is_finite() && t > 0.0) {
            return Err(RunError::Option {
                flag: "--end-time",
                message: format!("must be a finite number of seconds > 0 (got {t})"),
            });
        }
        sc.numerics.end_time = Some(t);
        sc.numerics.steps = None;
    }
    // The run length with the flags applied, before anything is built: a flag's error
    // names the flag, a file value's its key and line.
    crate::scenario::budget::check_run_length(&sc).map_err(|(key, message)| {
        match key.as_str() {
            "numerics.steps" if opts.steps.is_some() => RunError::Option {
                flag: "--steps",
                message,
            },
            "numerics.end_time" if opts.end_time.is_some() => RunError::Option {
                flag: "--end-time",
                message,
            },
            _ => sc.error_at(&key, message).into(),
        }
    })?;
    let (mut sim, limits) = prepare(sc.clone(), opts.allow_unstable_dt)?;
    let dir =
        io::outdir::prepare_output_dir(opts.out.as_deref(), &opts.runs_dir, &sc.name, opts.force)?;
    let scen_path = dir.join("scenario.toml");
    std::fs::write(&scen_path, sc.to_toml()).map_err(write_err(&scen_path))?;
    let total = sc.total_steps();
    if crate::interrupt::stop_after(sim.particles.len()) {
        // Stopped at the end of a big build: say so before its (long) first frames.
        let mut summary = initial_summary(&sc.name, &sim, limits);
        summary.status = "interrupted".into();
        summary.message = Some(
            "interrupted (Ctrl-C or a termination signal) during the set-up, before the first \
             frame"
                .into(),
        );
        summary.write_even_when_full(&dir.join("summary.json"))?;
        return Ok(RunOutcome { dir, summary });
    }
    let mut frames = Frames::new(&dir, &sim, &sc.output)?;
    let series_path = dir.join("series.csv");
    let mut columns: Vec<String> = [
        "step",
        "time_s",
        "kinetic_energy_j",
        "max_speed_m_s",
        "ppe_iterations",
        "ppe_residual",
        "ppe_rows",
        "dirichlet",
        "ms_step",
        "fluid_particles",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let mut observers = observers(&sc, &sim);
    for o in &observers {
        columns.extend(o.columns());
    }
    let mut series = Series::create(&series_path, columns).map_err(write_err(&series_path))?;

    let mut summary = initial_summary(&sc.name, &sim, limits);
    summary.write(&dir.join("summary.json"))?;
    // An output that fails mid-run stops the run, which says so in summary.json and
    // returns the error.
    let mut failure: Option<RunError> = frames.write(&sim).err();

    // Reserved for at most 2^16 steps: `total` comes from the user (bounded by the budget,
    // but a run may stop early).
    let reserve = total.min(1 << 16) as usize;
    let mut step_ms = Vec::with_capacity(reserve);
    let mut iters = Vec::with_capacity(reserve);
    let mut phases = [0.0f64; 6];
    let mut rows_sum = 0.0;
    let mut prog = progress::Progress::new(total, &sc.name, opts.quiet);
    let frame_dt = sc.output.frame_interval;
    let mut next_frame = frame_dt;
    let started = Instant::now();
    let mut status = "completed";
    let mut searches = 0u64;
    let mut message = None;
    while failure.is_none() && sim.steps < total {
        if INTERRUPTED.load(Ordering::SeqCst) {
            status = "interrupted";
            message = Some(format!(
                "interrupted (Ctrl-C or a termination signal) at step {}",
                sim.steps
            ));
            break;
        }
        let t = Instant::now();
        match sim.step() {
            Err(SimError::Interrupted(_)) => {
                status = "interrupted";
                message = Some(format!(
                    "interrupted (Ctrl-C or a termination signal) during the neighbour search \
                     of step {}",
                    sim.steps + 1
                ));
                break;
            }
            Ok(st) => {
                step_ms.push(t.elapsed().as_secs_f64() * 1e3);
                for o in observers.iter_mut() {
                    o.after_step(&sim, &st);
                }
                iters.push(st.ppe_iterations as f64);
                rows_sum += st.ppe_rows as f64;
                searches += u64::from(st.neighbour_rebuild);
                for (acc, v) in phases.iter_mut().zip([
                    st.neighbours_ms,
                    st.explicit_ms,
                    st.assembly_ms,
                    st.solve_ms,
                    st.correction_ms,
                    st.surface_ms,
                ]) {
                    *acc += v;
                }
            }
            Err(e) => {
                status = "diverged";
                message = Some(match &e {
                    SimError::Diverged { .. } | SimError::BoundaryLeft { .. } => format!(
                        "{e}; the last good frame (t = {:.6e} s) was written",
                        sim.time
                    ),
                    SimError::NoFluid(_) | SimError::Interrupted(_) => e.to_string(),
                });
                break;
            }
        }
        if sim.steps % sc.output.series_every == 0 || sim.steps == total {
            let mut row = vec![
                sim.steps as f64,
                sim.time,
                sim.kinetic_energy(),
                sim.max_speed(),
                sim.stats.ppe_iterations as f64,
                sim.stats.ppe_residual,
                sim.stats.ppe_rows as f64,
                sim.stats.dirichlet as f64,
                *step_ms.last().unwrap_or(&0.0),
                sim.particles.n_fluid() as f64,
            ];
            let stop = observers
                .iter_mut()
                .find_map(|o| match o.row(&mut sim, &mut row) {
                    observe::Verdict::Go => None,
                    observe::Verdict::Stop(s, m) => Some((s, m)),
                });
            if let Some((s, m)) = stop {
                status = s;
                message = Some(m);
                break;
            }
            if let Err(e) = series.row(&row).map_err(write_err(&series_path)) {
                failure = Some(e);
                break;
            }
            if let Some(m) = observers.iter().find_map(|o| o.settled(&sim)) {
                status = "equilibrium";
                message = Some(m);
                prog.update(sim.steps, sim.time);
                break;
            }
        }
        if frame_dt > 0.0 && sim.time >= next_frame - 1e-12 {
            if let Err(e) = frames.write(&sim) {
                failure = Some(e);
                break;
            }
            while next_frame <= sim.time + 1e-12 {
                next_frame += frame_dt;
            }
        }
        prog.update(sim.steps, sim.time);
    }
    prog.finish();
    if failure.is_none()
        && frames.last_time() != Some(sim.time)
        && let Err(e) = frames.write(&sim)
    {
        failure = Some(e);
    }
    if let Some(e) = &failure {
        status = "failed";
        message = Some(format!(
            "output failed at step {} (t = {:.6e} s): {e}",
            sim.steps, sim.time
        ));
    }
    let n = step_ms.len().max(1) as f64;
    summary.status = status.into();
    summary.message = message;
    summary.steps = sim.steps;
    summary.sim_time_s = sim.time;
    summary.wall_time_s = started.elapsed().as_secs_f64();
    summary.ms_per_step = Stat::of(&step_ms);
    summary.ppe_iterations = Stat::of(&iters);
    summary.ppe_rows_mean = rows_sum / n;
    summary.neighbour_searches = searches;
    summary.peak_memory_mb = io::memory::peak_memory_mb();
    summary.memory_mb = memory_report(&sim.memory_use(), sim.particles.len());
    summary.particles.fluid_final = sim.particles.n_fluid();
    summary.particles.removed = sim.removed;
    // `explicit_surface_model` is the part of `explicit` spent in the wetting model.
    let names = [
        "neighbours",
        "explicit",
        "assembly",
        "solve",
        "correction",
        "explicit_surface_model",
    ];
    for (name, v) in names.iter().zip(phases) {
        summary.phase_ms_per_step.insert(name.to_string(), v / n);
    }
    let mut fin = BTreeMap::new();
    fin.insert("kinetic_energy_j".into(), sim.kinetic_energy());
    fin.insert("max_speed_m_s".into(), sim.max_speed());
    summary.final_state = fin;
    for o in &observers {
        o.finish(&sim, &mut summary);
    }
    if let Ok(Some(w)) = sc.resolve_wetting() {
        if let Some(y) = w.young_angle_deg {
            summary.measurements.insert("young_angle_deg".into(), y);
        }
        // The angle the `kondo` model was given (eq. 6): what its drop should reach.
        if matches!(sc.wetting.model, WettingModel::Kondo(_))
            && let Some(p) = w.kondo_angle_deg
        {
            summary
                .measurements
                .insert("prescribed_angle_deg".into(), p);
        }
    }
    let written = summary.write_even_when_full(&dir.join("summary.json"));
    if let Some(e) = failure {
        return Err(e);
    }
    written?;
    Ok(RunOutcome { dir, summary })
}

/// The parts of [`crate::step::MemoryUse`] in MB, their total, and the total per particle
/// in bytes.
fn memory_report(m: &crate::step::MemoryUse, particles: usize) -> BTreeMap<String, f64> {
    let mb = |b: usize| b as f64 / 1048576.0;
    let mut out: BTreeMap<String, f64> = [
        ("particles", m.particles),
        ("neighbour_lists", m.neighbour_lists),
        ("verlet_candidates", m.verlet_candidates),
        ("wall_lists", m.wall_lists),
        ("ppe_matrix", m.ppe_matrix),
        ("total", m.total()),
    ]
    .into_iter()
    .map(|(k, b)| (k.to_string(), mb(b)))
    .collect();
    out.insert(
        "bytes_per_particle".into(),
        m.total() as f64 / particles.max(1) as f64,
    );
    out
}

/// summary.json at the start of a run: status `running`, the particle counts, the limits.
fn initial_summary(name: &str, sim: &Simulation, limits: Vec<stability::Limit>) -> Summary {
    Summary {
        scenario: name.to_string(),
        status: "running".into(),
        particles: Counts {
            fluid: sim.particles.n_fluid(),
            wall: sim.particles.count(Kind::Wall),
            dummy: sim.particles.count(Kind::Dummy),
            ..Default::default()
        },
        threads: rayon::current_num_threads(),
        stability: limits,
        version: env!("CARGO_PKG_VERSION").into(),
        pid: Some(std::process::id()),
        ..Default::default()
    }
}

/// What the run measures ([`observe`]): the surge front, the contact angles with the
/// equilibrium stop, the model's surface energy, the energy budget, as the scenario asks.
fn observers(sc: &Scenario, sim: &Simulation) -> Vec<Box<dyn observe::Observer>> {
    let mut out: Vec<Box<dyn observe::Observer>> = Vec::new();
    if sc.measure.surge_front {
        out.push(Box::new(observe::SurgeFront));
    }
    let wall_top = wall_top_z(sim);
    if sc.measure.contact_angle {
        out.push(Box::new(observe::ContactAngle::new(
            &sc.measure,
            sim,
            wall_top,
        )));
    }
    // Models that derive from an energy publish it with the gravitational and total energy.
    if sim.surface_energy().is_some() {
        out.push(Box::new(observe::Energy));
    }
    if let Some(b) = energy_budget(sc, sim, wall_top) {
        out.push(Box::new(observe::Budget(b)));
    }
    out
}

/// The energy budget of a drop on a plate ([`energy`]), None unless the run measures a
/// contact angle and the drop has an equilibrium angle: the Young angle of its solid, or
/// the angle the `kondo` model prescribes.
fn energy_budget(
    sc: &Scenario,
    sim: &Simulation,
    wall_top: Option<f64>,
) -> Option<energy::EnergyBudget> {
    let w = sc.resolve_wetting().ok().flatten()?;
    let eq = if matches!(sc.wetting.model, WettingModel::Kondo(_)) {
        w.kondo_angle_deg
    } else {
        w.young_angle_deg
    }?;
    let theta0 = drop_angles(sim, wall_top).volume?;
    let (nf, l0) = (sim.particles.n_fluid(), sim.radii.l0);
    let v = nf as f64 * l0.powi(3);
    let z_cm = sim.particles.pos[..nf].iter().map(|p| p.z).sum::<f64>() / nf as f64;
    // The wall surface is half a spacing above the top wall layer's centres (docs/method.md §13).
    let height = z_cm - (wall_top? + 0.5 * l0);
    energy::EnergyBudget::new(
        w.gamma_l,
        (v, sim.liquid.density * v, height),
        (theta0.to_radians(), eq.to_radians()),
        sc.numerics.gravity,
    )
}

/// series.csv / summary.json keys of the three contact angles.
pub const ANGLE_KEYS: [&str; 3] = [
    "contact_angle_half_deg",
    "contact_angle_fit_deg",
    "contact_angle_volume_deg",
];

/// Centre height of the top wall layer (horizontal plate), None without walls.
fn wall_top_z(sim: &Simulation) -> Option<f64> {
    let p = &sim.particles;
    (p.n_fluid()..p.len())
        .filter(|&i| p.kind[i] == Kind::Wall)
        .map(|i| p.pos[i].z)
        .reduce(f64::max)
}

/// The drop's contact angles now; surface particles from the wetting classification, else
/// the PPE free surface. The final averages are over the last `[measure]
/// equilibrium_window` (docs/method.md §13: average over the end of the run).
fn drop_angles(sim: &Simulation, wall_top: Option<f64>) -> measure::ContactAngles {
    let Some(z) = wall_top else {
        return measure::ContactAngles::default();
    };
    let nf = sim.particles.n_fluid();
    let surface: Vec<bool> = if sim.surface.class.len() == nf {
        sim.surface.class.iter().map(|c| c.is_surface()).collect()
    } else {
        sim.free_surface[..nf.min(sim.free_surface.len())].to_vec()
    };
    measure::contact_angles(&sim.particles.pos[..nf], &surface, z, sim.radii.l0)
}
