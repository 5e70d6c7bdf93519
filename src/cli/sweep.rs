//! Command-line arguments of `nureru sweep`; the library's [`SweepOptions`] holds the same
//! values, plain, and its defaults are the ones shown here.

use nureru::sweep::{self, Start, SweepOptions};
use std::path::PathBuf;

/// `nureru sweep`: the paper's Fig. 7, each Young angle with each model.
#[derive(Debug, Clone, clap::Args)]
pub struct SweepArgs {
    /// Particle spacing [m] (the paper's 1e-4 by default); dt scales as l0^1.5 from 1e-5 s.
    #[arg(long, conflicts_with = "coarse")]
    pub l0: Option<f64>,
    /// Coarse quick look: l0 = 0.15 mm.
    #[arg(long)]
    pub coarse: bool,
    /// Young angles [degrees], comma-separated (default: the paper's, 30 to 150 by 10).
    #[arg(long, value_delimiter = ',')]
    pub angles: Vec<f64>,
    /// Models, comma-separated: natsume, kondo, adhesion (default: natsume,kondo).
    #[arg(long, value_delimiter = ',')]
    pub models: Vec<String>,
    /// Runs at the same time (they share the thread pool).
    #[arg(long, short = 'j', default_value_t = sweep::JOBS)]
    pub jobs: usize,
    /// Simulated time limit of each run [s] (runs stop earlier at equilibrium).
    #[arg(long, default_value_t = sweep::END_TIME)]
    pub end_time: f64,
    /// Output directory (default: runs/sweep, then -2, -3, ...).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace nureru's files in an existing --out directory.
    #[arg(long)]
    pub force: bool,
    /// Override a value of every case's scenario, e.g. --set pressure.gamma_tm=0.01
    /// (repeatable; each case's scenario.toml records it). A key only one model reads, such
    /// as wetting.heaviside_width, needs --models with that model alone.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// The drop each case starts from: `hemisphere` (the paper's) or `young` (the cap of the
    /// case's Young angle with as many particles: an emergent angle must stay there).
    #[arg(long, default_value = "hemisphere", value_parser = parse_start)]
    pub start: Start,
}

/// `--start`: one of [`Start::ALL`] by name.
fn parse_start(s: &str) -> Result<Start, String> {
    super::parse_named(s, &Start::ALL, Start::name, "start")
}

impl SweepArgs {
    /// The library's options.
    pub fn options(self) -> SweepOptions {
        SweepOptions {
            l0: if self.coarse {
                Some(sweep::COARSE_L0)
            } else {
                self.l0
            },
            angles: or_default(self.angles, sweep::ANGLES.to_vec()),
            models: or_default(self.models, sweep::MODELS.map(String::from).to_vec()),
            jobs: self.jobs,
            end_time: self.end_time,
            out: self.out,
            force: self.force,
            set: self.set,
            start: self.start,
        }
    }
}

/// `given`, or `default` when the option was not given.
fn or_default<T>(given: Vec<T>, default: Vec<T>) -> Vec<T> {
    if given.is_empty() { default } else { given }
}
