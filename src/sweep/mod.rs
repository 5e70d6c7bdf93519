//! `nureru sweep`: the paper's Fig. 7 in one command (docs/method.md §12, §13). For each Young
//! angle θ it builds the purely dispersive synthetic solid of docs/method.md §12, runs the 4.1
//! drop with each wetting model to equilibrium, and writes `sweep.csv`, `sweep.md` and
//! `sweep.png` (measured against theoretical angle, both models, the y = x line). Each case
//! also gets the angle its model's forces hold a static lattice cap at
//! ([`crate::models::surface_tension::virtual_work`]), so that the table separates what the
//! force model asks for from what the dynamics make of it.

mod outputs;

use outputs::write_outputs;
pub use outputs::{errors, markdown};

use crate::models::surface_tension::virtual_work;
use crate::run::{self, RunOptions};
use crate::scenario::{Scenario, WettingModel};
use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The Young angles of the paper's Fig. 7 [degrees] (the default of `--angles`).
pub const ANGLES: [f64; 13] = [
    30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0,
];
/// The models swept by default.
pub const MODELS: [&str; 2] = ["natsume", "kondo"];
/// Runs at the same time by default.
pub const JOBS: usize = 2;
/// Simulated time limit of each run by default [s].
pub const END_TIME: f64 = 1.0;
/// The paper's spacing [m], the default.
pub const PAPER_L0: f64 = 1e-4;
/// The coarse quick look's spacing [m] (`--coarse`).
pub const COARSE_L0: f64 = 1.5e-4;

/// What `nureru sweep` does (the command line's arguments, plain; src/cli/sweep.rs).
#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// Particle spacing [m] (default [`PAPER_L0`]); dt scales as l0^1.5 from 1e-5 s.
    pub l0: Option<f64>,
    /// Young angles [degrees].
    pub angles: Vec<f64>,
    /// Models by name.
    pub models: Vec<String>,
    /// Runs at the same time (they share the thread pool).
    pub jobs: usize,
    /// Simulated time limit of each run [s] (runs stop earlier at equilibrium).
    pub end_time: f64,
    /// Output directory (default: runs/sweep, then -2, -3, ...).
    pub out: Option<PathBuf>,
    /// Replace nureru's files in an existing `out` directory.
    pub force: bool,
    /// `KEY=VALUE` overrides of every case's scenario (each case's scenario.toml records
    /// them).
    pub set: Vec<String>,
    /// The drop each case starts from.
    pub start: Start,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            l0: None,
            angles: ANGLES.to_vec(),
            models: MODELS.map(String::from).to_vec(),
            jobs: JOBS,
            end_time: END_TIME,
            out: None,
            force: false,
            set: Vec::new(),
            start: Start::Hemisphere,
        }
    }
}

/// The initial drop of every case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// The 4.1 hemisphere of radius 1 mm (the paper's start, 90°).
    Hemisphere,
    /// The spherical cap of the case's Young angle holding as many particles as the
    /// hemisphere (see `young_cap_volume`).
    /// A drop whose angle emerges from its forces settles at the same angle from either
    /// start; one that moves away from Young here is driven there by the model, not stalled
    /// on its way from 90°.
    Young,
}

impl Start {
    /// Every start, in the order `--start` lists them.
    pub const ALL: [Start; 2] = [Start::Hemisphere, Start::Young];

    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Start::Hemisphere => "hemisphere",
            Start::Young => "young",
        }
    }

    /// The `[[geometry]]` table of the drop of Young angle `theta` [degrees] at spacing `l0`.
    fn geometry(self, theta: f64, l0: f64) -> String {
        match self {
            Start::Hemisphere => format!(
                "type = \"hemisphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = {HEMISPHERE_RADIUS:e}\n"
            ),
            Start::Young => format!(
                "type = \"cap\"\nbase_center = [0.0, 0.0, 0.0]\ncontact_angle_deg = {theta:e}\n\
                 volume = {:e}\n",
                young_cap_volume(theta.to_radians(), l0)
            ),
        }
    }

    /// Its name in `sweep.md`.
    fn describe(self) -> &'static str {
        match self {
            Start::Hemisphere => "the paper's hemisphere (R = 1 mm, 90°)",
            Start::Young => "the cap of each case's Young angle (--start young)",
        }
    }
}

/// Radius of the paper's initial hemisphere [m] (4.1: a 2 mm drop).
const HEMISPHERE_RADIUS: f64 = 1e-3;

/// Volume [m³] of the cap of contact angle `theta` [rad] whose lattice drop holds as many
/// particles as the hemisphere's. Both shapes take the lattice points inside them with the
/// base plane on a lattice layer, so a drop of cap volume V and base radius a holds about
/// (V + π a² l0 / 2) / l0³ particles: the base layer adds half a layer. A flat cap's base is
/// wide, so it needs a smaller V; the fixed point contracts by about π a² l0 / (3 V) < 1.
fn young_cap_volume(theta: f64, l0: f64) -> f64 {
    use std::f64::consts::PI;
    let r = HEMISPHERE_RADIUS;
    let target = 2.0 / 3.0 * PI * r.powi(3) + 0.5 * PI * r * r * l0;
    let mut v = 2.0 / 3.0 * PI * r.powi(3);
    for _ in 0..50 {
        let a = crate::cap::cap_radius(v, theta) * theta.sin();
        v = target - 0.5 * PI * a * a * l0;
    }
    v
}

/// What every case of one sweep shares.
#[derive(Debug, Clone, Copy)]
struct Plan<'a> {
    l0: f64,
    end: f64,
    start: Start,
    set: &'a [String],
}

/// One finished case.
#[derive(Debug, Clone)]
pub struct Case {
    /// Model name.
    pub model: String,
    /// Young angle [degrees].
    pub young: f64,
    /// θ/2, fit and volume angles [degrees] (NaN when not measured).
    pub half: f64,
    /// Cap-fit angle.
    pub fit: f64,
    /// Volume-consistent angle.
    pub volume: f64,
    /// Steps run.
    pub steps: u64,
    /// Wall time [s].
    pub wall_s: f64,
    /// Run status.
    pub status: String,
    /// Peak kinetic energy and the surface force's work, each over the energy the drop can
    /// release ([`crate::run::energy`]; NaN without a budget).
    pub energy_ratios: (f64, f64),
    /// The angle the model's forces hold a static lattice cap of the drop's volume at
    /// ([`virtual_work::preferred_angles`]) [degrees]; NaN when they hold none in 20–160°.
    pub static_angle: f64,
}

impl Case {
    /// (θ_half − θ_Y) / θ_Y (docs/method.md §13).
    pub fn rel_error_half(&self) -> f64 {
        (self.half - self.young) / self.young
    }
}

/// The 4.1 drop on the synthetic solid of Young angle `theta` at spacing `l0`, starting from
/// `start`.
pub fn scenario_text(model: &str, theta: f64, l0: f64, end_time: f64, start: Start) -> String {
    let dt = 1e-5 * (l0 / 1e-4).powf(1.5);
    let count = (0.01 / l0).round() as u32;
    format!(
        "name = \"sweep-{model}-{theta:03.0}\"\n\
         description = \"sweep case: {model} on the synthetic solid of Young angle {theta} deg\"\n\
         [numerics]\nl0 = {l0:e}\ndt = {dt:e}\nend_time = {end_time:e}\ngravity = [0.0, 0.0, -9.81]\n\
         [fluid]\nmaterial = \"water\"\n{pressure}\
         [wetting]\nmodel = \"{model}\"\nyoung_angle_deg = {theta:e}\n\
         [measure]\ncontact_angle = true\nequilibrium = true\n\
         [[geometry]]\n{drop}\
         [[geometry]]\ntype = \"plate\"\ncenter = [0.0, 0.0, {z:e}]\ncount = [{count}, {count}]\nwall_layers = 1\ndummy_layers = 3\n\
         [domain]\nmargin = 20.0\n\
         [output]\nframe_interval = 0.05\nseries_every = 20\n",
        z = -l0,
        drop = start.geometry(theta, l0),
        pressure = WettingModel::named(model)
            .map(|m| m.pressure_table())
            .filter(|t| !t.is_empty())
            .map_or(String::new(), |t| format!("[pressure]\n{t}"))
    )
}

/// Run the sweep; returns the cases in (model, angle) order.
pub fn run_sweep(args: &SweepOptions) -> Result<(PathBuf, Vec<Case>)> {
    let l0 = args.l0.unwrap_or(PAPER_L0);
    if !(l0 > 0.0 && l0 <= 5e-4) {
        bail!("--l0 must be in (0, 5e-4] m, got {l0}");
    }
    if let Some(t) = args.angles.iter().find(|t| !(**t > 0.0 && **t < 180.0)) {
        bail!("--angles: {t} is not in (0, 180) degrees");
    }
    if let Some(m) = args
        .models
        .iter()
        .find(|m| WettingModel::named(m).is_none_or(|w| w == WettingModel::None))
    {
        let known = &WettingModel::NAMES[1..];
        bail!("--models: unknown model `{m}`; known: {}", known.join(", "));
    }
    if !(args.end_time.is_finite() && args.end_time > 0.0) {
        bail!(
            "--end-time: must be a finite number of seconds > 0 (got {})",
            args.end_time
        );
    }
    let plan = Plan {
        l0,
        end: args.end_time,
        start: args.start,
        set: &args.set,
    };
    // A bad --set stops the sweep before anything is written.
    if let Some(&theta) = args.angles.first() {
        for m in &args.models {
            case_scenario(m, theta, &plan)?;
        }
    }
    let dir = crate::io::outdir::prepare_output_dir(
        args.out.as_deref(),
        Path::new("runs"),
        "sweep",
        args.force,
    )?;
    let todo: Vec<(String, f64)> = args
        .models
        .iter()
        .flat_map(|m| args.angles.iter().map(move |&t| (m.clone(), t)))
        .collect();
    let bar = indicatif::ProgressBar::new(todo.len() as u64).with_style(
        indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} cases, {elapsed} ({msg})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_message("static cap forces, before the runs");
    let statics = static_angles(&args.models, &args.angles, &plan)?;
    let queue = Mutex::new(todo.iter().enumerate());
    let done: Mutex<Vec<(usize, Result<Case>)>> = Mutex::new(Vec::new());
    // Several runs at once already keep the cores busy: their PPE solves stay on one
    // thread each while the sweep runs (same results, see `pressure::pcg_halves`).
    if args.jobs > 1 {
        crate::pressure::pcg_halves::set_split(false);
    }
    std::thread::scope(|s| {
        for _ in 0..args.jobs.max(1) {
            s.spawn(|| {
                // The guard is moved into `map` and dropped there: the lock is not held
                // while the case runs.
                while let Some((k, (model, theta))) =
                    queue.lock().map(|mut q| q.next()).ok().flatten()
                {
                    let r = run_case(&dir, model, *theta, &plan);
                    bar.inc(1);
                    bar.set_message(format!("{model} {theta}°"));
                    if let Ok(mut d) = done.lock() {
                        d.push((k, r));
                    }
                }
            });
        }
    });
    crate::pressure::pcg_halves::set_split(true);
    bar.finish_and_clear();
    let mut done = done.into_inner().unwrap_or_default();
    done.sort_by_key(|d| d.0);
    let mut cases: Vec<Case> = done.into_iter().map(|(_, r)| r).collect::<Result<_>>()?;
    for (c, s) in cases.iter_mut().zip(statics) {
        c.static_angle = s.unwrap_or(f64::NAN);
    }
    write_outputs(&dir, &cases, args.start)?;
    // The sweep's own directory has no frames (each case has its own): drop the empty
    // frames/ the output-directory helper made. `remove_dir` leaves a non-empty one alone.
    let _ = std::fs::remove_dir(dir.join(crate::io::outdir::FRAMES_DIR));
    Ok((dir, cases))
}

/// The static preferred angle of every (model, angle) case, in the order of the cases: the
/// drop's radius in l0 and each model's `[wetting]` table (with the `--set` overrides) as
/// the case's scenario has them; for `kondo` the prescribed angle. It does not depend on
/// the start: the caps are the lattice caps of every angle.
fn static_angles(models: &[String], angles: &[f64], plan: &Plan) -> Result<Vec<Option<f64>>> {
    let mut out = Vec::new();
    for m in models {
        let Some(&first) = angles.first() else {
            continue;
        };
        let spec = case_scenario(m, first, plan)?.1.wetting.model;
        let (model, prescribed) = match &spec {
            WettingModel::Kondo(p) => (virtual_work::Model::Kondo, p.contact_angle_deg),
            WettingModel::Adhesion(_) => (virtual_work::Model::Adhesion, None),
            _ => (virtual_work::Model::Natsume, None),
        };
        let forced: Vec<f64> = angles.iter().map(|&t| prescribed.unwrap_or(t)).collect();
        out.extend(virtual_work::preferred_angles(
            model,
            &forced,
            1e-3 / plan.l0,
            &spec.cap_reading(),
        ));
    }
    Ok(out)
}

/// Name and scenario of one case, with the sweep's `--set` overrides.
fn case_scenario(model: &str, theta: f64, plan: &Plan) -> Result<(String, Scenario)> {
    let text = scenario_text(model, theta, plan.l0, plan.end, plan.start);
    let name = format!("{model}-{theta:03.0}");
    let sc = Scenario::from_toml_with_overrides(&text, &format!("{name}.toml"), plan.set).map_err(
        |e| {
            // A key this model does not read but another one does (a typo reads nowhere).
            let ignored = e
                .key()
                .and_then(|k| k.strip_prefix("wetting."))
                .is_some_and(|k| {
                    let readers = WettingModel::readers_of(k);
                    !readers.is_empty() && !readers.contains(&model)
                });
            let e = anyhow::Error::from(e);
            if ignored {
                e.context(format!(
                    "--set names a key the `{model}` cases do not read: sweep the model \
                     that reads it alone (--models)"
                ))
            } else {
                e
            }
        },
    )?;
    Ok((name, sc))
}

fn run_case(dir: &Path, model: &str, theta: f64, plan: &Plan) -> Result<Case> {
    let (name, sc) = case_scenario(model, theta, plan)?;
    let opts = RunOptions::quiet_into(dir.join(&name));
    let out = run::run(sc, &opts).with_context(|| format!("sweep case {name}"))?;
    let m = &out.summary.measurements;
    let get = |k: &str| m.get(k).copied().unwrap_or(f64::NAN);
    Ok(Case {
        model: model.to_string(),
        young: theta,
        half: get("contact_angle_half_deg"),
        fit: get("contact_angle_fit_deg"),
        volume: get("contact_angle_volume_deg"),
        steps: out.summary.steps,
        wall_s: out.summary.wall_time_s,
        status: out.summary.status.clone(),
        energy_ratios: out
            .summary
            .energy_budget
            .as_ref()
            .map_or((f64::NAN, f64::NAN), |e| {
                (e.kinetic_peak_ratio, e.surface_work_ratio)
            }),
        static_angle: f64::NAN,
    })
}

#[cfg(test)]
mod tests;
