//! `nureru` command line (clap): run, scenarios, scenario show, materials, mesh, render.

mod cli;

use anyhow::Result;
use clap::{Parser, Subcommand};
use nureru::models::kitazaki_hata1972 as materials;
use nureru::run::{self, RunOptions};
use nureru::scenario::builtin;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "nureru",
    version,
    about = "MPS simulation of liquid droplets on solid surfaces"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Worker threads for the parallel phases (default: one per core, or RAYON_NUM_THREADS);
    /// results with the default solver are bit-identical for any N.
    #[arg(long, global = true, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
}

#[derive(Subcommand)]
enum Command {
    /// Run a built-in scenario (by name) or a scenario file; default: the built-in default.
    Run {
        /// Built-in scenario name or path to a TOML file.
        scenario: Option<String>,
        /// Output directory (default: runs/<scenario>, never overwriting an earlier run).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Number of steps (overrides the scenario).
        #[arg(long, conflicts_with = "end_time")]
        steps: Option<u64>,
        /// End time in seconds (overrides the scenario).
        #[arg(long)]
        end_time: Option<f64>,
        /// Override a scenario value, e.g. --set numerics.dt=1e-4 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Replace nureru's files in an existing --out directory.
        #[arg(long)]
        force: bool,
        /// Run even when dt exceeds a stability limit.
        #[arg(long)]
        allow_unstable_dt: bool,
        /// Most particles the geometry may make (default 10^7, about 1.2 GB); the same as
        /// --set numerics.max_particles=N.
        #[arg(long, value_name = "N")]
        max_particles: Option<u64>,
        /// No progress output.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Write RUN_DIR/plots/*.png from RUN_DIR/series.csv.
    Plot {
        /// A run's output directory.
        run_dir: PathBuf,
    },
    /// Write RUN_DIR/report.html (self-contained; makes the plots too).
    Report {
        /// A run's output directory.
        run_dir: PathBuf,
    },
    /// List the built-in scenarios.
    Scenarios,
    /// Built-in scenario commands.
    Scenario {
        #[command(subcommand)]
        action: ScenarioAction,
    },
    /// Print the materials library: every solid's gamma_s, gamma_sl (eq. 40), Young angle
    /// (eq. 5), W_a (eq. 28) and W_s (eq. 33) with the chosen liquid.
    Materials {
        /// Liquid to wet the solids with.
        #[arg(long, default_value = "water")]
        liquid: String,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Reconstruct liquid surface meshes (PLY + OBJ) of a run's frames.
    Mesh(cli::mesh::MeshArgs),
    /// Render pictures (PNG, or an animated GIF) of a run's frames.
    Render(cli::render::RenderArgs),
    /// Free water drop without gravity (docs/method.md §11.6): its core pressure against the
    /// Laplace pressure 2γ/R, its roundness, and the `wetting.calibration_relaxed` that would
    /// make the two pressures agree.
    Calibrate {
        /// Drop radius [l0].
        #[arg(long, default_value_t = 10.0)]
        radius: f64,
        /// Steps of 0.01 ms.
        #[arg(long, default_value_t = 2000)]
        steps: u64,
        /// Average the core pressure from this step on.
        #[arg(long, default_value_t = 500)]
        average_from: u64,
        /// Also print the drop every N steps: speeds, kinetic energy and the surface
        /// force's work over the surface energy, radius spread and inertia anisotropy (how
        /// the spurious currents grow).
        #[arg(long, value_name = "N")]
        every: Option<u64>,
        #[command(flatten)]
        drop: DropOverrides,
    },
    /// Release a free drop as a spheroid and compare its l = 2 oscillation with Rayleigh's
    /// period and Lamb's viscous decay (the dynamic check of the calibrated surface tension).
    Oscillate {
        /// Volume-equivalent drop radius [l0].
        #[arg(long, default_value_t = 10.0)]
        radius: f64,
        /// Aspect ratio c/a of the released spheroid (c along z).
        #[arg(long, default_value_t = 1.2)]
        aspect: f64,
        /// Steps of 0.01 ms.
        #[arg(long, default_value_t = 2000)]
        steps: u64,
        /// Also print the deformation D every N steps.
        #[arg(long, value_name = "N")]
        every: Option<u64>,
        #[command(flatten)]
        drop: DropOverrides,
    },
    /// The paper's Fig. 7: every Young angle with each wetting model to equilibrium;
    /// writes sweep.csv, sweep.md and sweep.png.
    Sweep(cli::sweep::SweepArgs),
}

/// The scenario overrides `nureru calibrate` and `nureru oscillate` share.
#[derive(clap::Args)]
struct DropOverrides {
    /// Override a scenario value, e.g. --set wetting.eq37_direction=normal (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Run even when dt exceeds a stability limit.
    #[arg(long)]
    allow_unstable_dt: bool,
}

impl DropOverrides {
    /// The `--set` overrides, plus `numerics.allow_unstable_dt = true` for
    /// `--allow-unstable-dt`.
    fn into_set(self) -> Vec<String> {
        let mut set = self.set;
        if self.allow_unstable_dt {
            set.push("numerics.allow_unstable_dt=true".into());
        }
        set
    }
}

#[derive(Subcommand)]
enum ScenarioAction {
    /// Print a built-in scenario's TOML (copy it to make your own).
    Show {
        /// Scenario name.
        name: String,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    // The command runs on a worker of the thread pool rather than on the main thread: each
    // parallel pass of a step then starts where the previous one ended, with one pool thread
    // to wake instead of two, and the main thread does not sleep and wake around every pass.
    let mut pool = rayon::ThreadPoolBuilder::new().stack_size(8 << 20);
    if let Some(n) = cli.threads {
        pool = pool.num_threads(n.into());
    }
    let pool = pool.build();
    let outcome = match pool {
        Ok(pool) => pool.install(|| dispatch(cli)),
        Err(e) if cli.threads.is_some() => Err(anyhow::anyhow!("--threads: {e}")),
        Err(_) => dispatch(cli),
    };
    match outcome {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(exit_code(&e))
        }
    }
}

/// The exit code of a failed command: 1 for a simulation that diverged (`calibrate`,
/// `oscillate`), 3 for an I/O failure (disk full, permission, ...), 2 for bad input
/// (including a missing input file). `run` returns 0 or 1 itself.
fn exit_code(e: &anyhow::Error) -> u8 {
    use nureru::calibrate::FreeDropError;
    use nureru::scenario::ScenarioError;
    let bad_scenario = e.chain().any(|c| {
        c.is::<ScenarioError>()
            || matches!(
                c.downcast_ref::<run::RunError>(),
                Some(run::RunError::Scenario(_))
            )
    });
    if bad_scenario {
        return 2;
    }
    if e.chain()
        .any(|c| matches!(c.downcast_ref(), Some(FreeDropError::Sim(_))))
    {
        return 1;
    }
    match e.chain().find_map(|c| c.downcast_ref::<std::io::Error>()) {
        Some(io) if io.kind() == std::io::ErrorKind::NotFound => 2,
        Some(_) => 3,
        None => 2,
    }
}

fn dispatch(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Sweep(args) => {
            ctrlc::set_handler(|| {
                run::INTERRUPTED.store(true, std::sync::atomic::Ordering::SeqCst)
            })
            .ok();
            let opts = args.options();
            let (dir, cases) = nureru::sweep::run_sweep(&opts)?;
            print!("{}", nureru::sweep::markdown(&cases, opts.start));
            println!("output: {}", dir.display());
            Ok(ExitCode::SUCCESS)
        }
        Command::Mesh(args) => args.run().map(|()| ExitCode::SUCCESS),
        Command::Render(args) => args.run().map(|()| ExitCode::SUCCESS),
        Command::Materials { liquid, json } => {
            let report = materials::report(&liquid).map_err(|e| anyhow::anyhow!(e))?;
            if json {
                println!("{}", serde_json::to_string_pretty(&report)?);
            } else {
                print!("{}", materials::render_text(&report));
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Plot { run_dir } => {
            for p in nureru::plot::plot_run(&run_dir)? {
                println!("{}", p.display());
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Report { run_dir } => {
            nureru::plot::plot_run(&run_dir)?;
            println!("{}", nureru::report::write_report(&run_dir)?.display());
            Ok(ExitCode::SUCCESS)
        }
        Command::Oscillate {
            radius,
            aspect,
            steps,
            every,
            drop,
        } => oscillate(radius, aspect, steps, every, &drop.into_set()),
        Command::Calibrate {
            radius,
            steps,
            average_from,
            every,
            drop,
        } => {
            let set = drop.into_set();
            if !(2.0..=30.0).contains(&radius) {
                anyhow::bail!("--radius must be in [2, 30] l0, got {radius}");
            }
            if average_from >= steps {
                anyhow::bail!("--average-from ({average_from}) must be below --steps ({steps})");
            }
            let sc = nureru::calibrate::reference_scenario(radius, steps, &set)?;
            if every == Some(0) {
                anyhow::bail!("--every must be at least 1 step");
            }
            let d = nureru::calibrate::free_drop(sc, average_from, every.unwrap_or(0), true)?;
            if !d.series.is_empty() {
                println!(
                    "   step  rms [m/s]  max [m/s]  KE/(γA)  work/(γA)  spread [%]  anisotropy  \
                     predictor  collisions  correction"
                );
                for s in &d.series {
                    let [pred, coll, corr] = s.stage_gain_over_surface;
                    println!(
                        "{:7}  {:9.4}  {:9.4}  {:7.4}  {:9.4}  {:10.2}  {:10.3}  {pred:9.4}  \
                         {coll:10.4}  {corr:10.4}",
                        s.step,
                        s.speed_rms_max.0,
                        s.speed_rms_max.1,
                        s.kinetic_over_surface,
                        s.work_over_surface,
                        100.0 * s.radius_spread,
                        s.anisotropy
                    );
                }
            }
            // Without surface tension (`wetting.model = "none"`) there is no Laplace
            // pressure to compare with: say so instead of printing NaN.
            let (ratio, suggested) = if d.laplace > 0.0 {
                (
                    format!("ratio {:.3}", d.core_pressure / d.laplace),
                    format!("{:.3}", d.suggested_factor()),
                )
            } else {
                ("no surface tension".into(), "n/a".into())
            };
            println!(
                "free drop: {} particles, R = {radius} l0, {steps} steps
  core pressure  {:.1} Pa (mean of steps {average_from}..{steps})
  2 gamma / R    {:.1} Pa  ({ratio})
  surface radius {:.2}..{:.2} l0, spread {:.2} %
  speed          {:.3} m/s rms, {:.3} m/s max (spurious currents: the drop should be at rest)
  calibration_relaxed used {:.3}; to match 2 gamma / R: {suggested}",
                d.particles,
                d.core_pressure,
                d.laplace,
                d.radius_range_l0.0,
                d.radius_range_l0.1,
                100.0 * d.radius_spread,
                d.speed_rms_max.0,
                d.speed_rms_max.1,
                d.relaxed_factor,
            );
            Ok(ExitCode::SUCCESS)
        }
        Command::Scenarios => {
            for (name, text) in builtin::SCENARIOS {
                let sc = builtin::load(name, &[])?;
                let mark = if *name == builtin::DEFAULT {
                    " (default)"
                } else {
                    ""
                };
                let _ = text;
                println!("{name:<16}{mark:<10} {}", sc.description);
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Scenario {
            action: ScenarioAction::Show { name },
        } => {
            let text = builtin::text(&name).ok_or_else(|| {
                anyhow::anyhow!("no built-in scenario `{name}` (see `nureru scenarios`)")
            })?;
            print!("{text}");
            Ok(ExitCode::SUCCESS)
        }
        Command::Run {
            scenario,
            out,
            steps,
            end_time,
            set,
            force,
            allow_unstable_dt,
            max_particles,
            quiet,
        } => {
            // Before anything is built: the set-up checks the flag too.
            ctrlc::set_handler(|| {
                run::INTERRUPTED.store(true, std::sync::atomic::Ordering::SeqCst)
            })
            .ok();
            let name = scenario.unwrap_or_else(|| builtin::DEFAULT.to_string());
            let mut set = set;
            if let Some(n) = max_particles {
                set.push(format!("numerics.max_particles={n}"));
            }
            let sc = builtin::load(&name, &set)?;
            let opts = RunOptions {
                out,
                runs_dir: PathBuf::from("runs"),
                force,
                steps,
                end_time,
                allow_unstable_dt,
                quiet,
            };
            let outcome = match run::run(sc, &opts) {
                // Ctrl-C / SIGTERM during the build: a stop the user asked for, exit 0.
                Err(e @ run::RunError::Interrupted(_)) => {
                    eprintln!("{e}");
                    return Ok(ExitCode::SUCCESS);
                }
                r => r?,
            };
            let summary = serde_json::to_value(&outcome.summary).unwrap_or_default();
            eprint!("{}", nureru::report::human_summary(&summary, &outcome.dir));
            println!("output: {}", outcome.dir.display());
            Ok(if outcome.ok() {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
    }
}

/// `nureru oscillate`: the spheroid's turning points, period and decay against theory.
fn oscillate(
    radius: f64,
    aspect: f64,
    steps: u64,
    every: Option<u64>,
    set: &[String],
) -> Result<ExitCode> {
    use nureru::oscillation;
    if !(2.0..=30.0).contains(&radius) {
        anyhow::bail!("--radius must be in [2, 30] l0, got {radius}");
    }
    if !(aspect > 1.0 && aspect <= 2.0) {
        anyhow::bail!("--aspect must be in (1, 2], got {aspect}");
    }
    if every == Some(0) {
        anyhow::bail!("--every must be at least 1 step");
    }
    let sc = oscillation::spheroid_scenario(radius, aspect, steps, set)?;
    let o = oscillation::oscillate(sc, true)?;
    if let Some(n) = every {
        println!("  t [ms]  D");
        for (t, d) in o.series.iter().step_by(n as usize) {
            println!("{:8.3}  {d:+.5}", 1e3 * t);
        }
    }
    let ms = |t: f64| format!("{:.3} ms", 1e3 * t);
    println!(
        "{} particles, R = {:.2} l0, released at D = {:+.4}",
        o.particles,
        o.radius / 1.0e-4,
        o.series[0].1
    );
    for tp in &o.turning_points {
        println!(
            "  turning point at {}: D = {:+.4}",
            ms(tp.time),
            tp.deformation
        );
    }
    println!("Rayleigh l = 2 period: {}", ms(o.rayleigh_period));
    match o.period() {
        Some(p) => println!(
            "measured period:       {} ({:+.1} %; effective surface tension {:.2} γ_l)",
            ms(p),
            100.0 * (p / o.rayleigh_period - 1.0),
            (o.rayleigh_period / p).powi(2)
        ),
        None => println!("measured period:       fewer than three turning points; run longer"),
    }
    println!("Lamb l = 2 decay rate: {:.2} 1/s", o.lamb_decay_rate);
    match o.decay_rate() {
        Some(k) => println!(
            "measured decay rate:   {k:.2} 1/s ({:.1}× Lamb's)",
            k / o.lamb_decay_rate
        ),
        None => println!("measured decay rate:   fewer than three swings; run longer"),
    }
    Ok(ExitCode::SUCCESS)
}
