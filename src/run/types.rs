//! What a run is given and what it returns: [`RunOptions`], [`RunError`], [`RunOutcome`].

use super::summary::Summary;
use crate::io;
use crate::scenario::ScenarioError;
use crate::stability;
use std::path::{Path, PathBuf};

/// How to run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Output directory (None: `runs/<scenario>`, never overwriting).
    pub out: Option<PathBuf>,
    /// Base folder of default output directories.
    pub runs_dir: PathBuf,
    /// Replace nureru's files in an existing `out`.
    pub force: bool,
    /// Override the number of steps.
    pub steps: Option<u64>,
    /// Override the end time [s].
    pub end_time: Option<f64>,
    /// Run even when dt exceeds a stability limit.
    pub allow_unstable_dt: bool,
    /// No progress output.
    pub quiet: bool,
}

impl RunOptions {
    /// A quiet run of the scenario as written into `out`, replacing nureru's files there
    /// (sweep cases, tests).
    pub fn quiet_into(out: PathBuf) -> Self {
        let runs_dir = out
            .parent()
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        Self {
            out: Some(out),
            runs_dir,
            force: true,
            steps: None,
            end_time: None,
            allow_unstable_dt: false,
            quiet: true,
        }
    }
}

/// Anything that stops a run before it starts, or an output failure.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Bad scenario.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// Unstable dt.
    #[error(transparent)]
    Unstable(#[from] stability::UnstableDt),
    /// Output failure.
    #[error(transparent)]
    Io(#[from] io::IoError),
    /// A command-line value that cannot be run (named by its flag).
    #[error("{flag}: {message}")]
    Option {
        /// The flag, e.g. `--end-time`.
        flag: &'static str,
        /// What is wrong.
        message: String,
    },
    /// Ctrl-C or a termination signal during the set-up, before the output directory was
    /// made (nothing was written).
    #[error("{0}; nothing was written")]
    Interrupted(String),
    /// Output failure (plain std).
    #[error("writing {path}: {source}")]
    Write {
        /// File.
        path: PathBuf,
        /// OS error.
        source: std::io::Error,
    },
}

/// The result of a run that started.
#[derive(Debug)]
pub struct RunOutcome {
    /// Where the files are.
    pub dir: PathBuf,
    /// What summary.json says.
    pub summary: Summary,
}

impl RunOutcome {
    /// Whether the run completed (or was interrupted by the user) without diverging.
    pub fn ok(&self) -> bool {
        matches!(
            self.summary.status.as_str(),
            "completed" | "interrupted" | "equilibrium"
        )
    }
}
