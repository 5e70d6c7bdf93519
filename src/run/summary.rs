//! `summary.json` and `series.csv` (the output contract, README.md "Output contract").

use serde::Serialize;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

/// Particle counts.
#[derive(Debug, Clone, Serialize, Default)]
pub struct Counts {
    /// Fluid particles at the start.
    pub fluid: usize,
    /// Wall particles.
    pub wall: usize,
    /// Dummy wall particles.
    pub dummy: usize,
    /// Fluid particles at the end.
    pub fluid_final: usize,
    /// Fluid particles removed for leaving the domain.
    pub removed: usize,
}

/// Mean and median.
#[derive(Debug, Clone, Serialize, Default)]
pub struct Stat {
    /// Mean.
    pub mean: f64,
    /// Median.
    pub median: f64,
    /// Maximum.
    pub max: f64,
}

impl Stat {
    /// Statistics of a sample (zeros when empty).
    pub fn of(v: &[f64]) -> Self {
        if v.is_empty() {
            return Self::default();
        }
        let mut s = v.to_vec();
        s.sort_by(f64::total_cmp);
        let m = s.len() / 2;
        let median = if s.len() % 2 == 1 {
            s[m]
        } else {
            0.5 * (s[m - 1] + s[m])
        };
        Self {
            mean: s.iter().sum::<f64>() / s.len() as f64,
            median,
            max: s[s.len() - 1],
        }
    }
}

/// The run summary.
#[derive(Debug, Clone, Serialize, Default)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// `completed`, `diverged`, `interrupted`, `running`.
    pub status: String,
    /// Human-readable diagnosis for a run that did not complete.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
    /// Particle counts.
    pub particles: Counts,
    /// Steps done.
    pub steps: u64,
    /// Simulated time [s].
    pub sim_time_s: f64,
    /// Wall-clock time of the stepping loop [s].
    pub wall_time_s: f64,
    /// Wall time per step [ms].
    pub ms_per_step: Stat,
    /// Mean wall time per step of each phase [ms].
    pub phase_ms_per_step: BTreeMap<String, f64>,
    /// Peak resident memory [MB].
    pub peak_memory_mb: Option<f64>,
    /// Heap memory of the simulation's largest parts at the end [MB] (particles,
    /// neighbour_lists, verlet_candidates, wall_lists, ppe_matrix, total) and `total` per
    /// particle [bytes] as `bytes_per_particle`.
    #[serde(default)]
    pub memory_mb: BTreeMap<String, f64>,
    /// PCG iterations per step.
    pub ppe_iterations: Stat,
    /// Mean number of PPE unknowns.
    pub ppe_rows_mean: f64,
    /// Steps whose neighbour lists needed a cell search (the others only filtered the
    /// Verlet candidates; `numerics.neighbour_skin`).
    #[serde(default)]
    pub neighbour_searches: u64,
    /// Threads used.
    pub threads: usize,
    /// Time-step limits checked before the run.
    pub stability: Vec<crate::stability::Limit>,
    /// Final diagnostics (kinetic energy, max speed, ...).
    pub final_state: BTreeMap<String, f64>,
    /// A drop on a plate: its peak kinetic energy against the energy it can release.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub energy_budget: Option<super::energy::EnergyBudget>,
    /// Scenario measurements at the end (e.g. `surge_front_m`).
    #[serde(flatten)]
    pub measurements: BTreeMap<String, f64>,
    /// nureru version.
    pub version: String,
    /// Process id of the run, so that a summary left at `running` by a process that is
    /// gone (killed, crashed) can be reported as `abandoned`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pid: Option<u32>,
}

impl Summary {
    /// Write atomically as pretty JSON.
    pub fn write(&self, path: &Path) -> Result<(), crate::io::IoError> {
        let text = serde_json::to_string_pretty(self).unwrap_or_else(|_| "{}".into());
        crate::io::write_atomic(path, text.as_bytes())
    }

    /// Write atomically, else (a full disk has no room for the temporary copy) overwrite
    /// the earlier `summary.json` in place: truncating it frees its blocks first. The
    /// error returned is the atomic write's when the fallback also fails.
    pub fn write_even_when_full(&self, path: &Path) -> Result<(), crate::io::IoError> {
        let atomic = self.write(path);
        if atomic.is_ok() {
            return atomic;
        }
        let text = serde_json::to_string_pretty(self).unwrap_or_else(|_| "{}".into());
        match std::fs::write(path, text.as_bytes()) {
            Ok(()) => Ok(()),
            Err(_) => atomic,
        }
    }
}

/// Appends one CSV row per recorded step, flushed every row.
pub struct Series {
    file: std::io::BufWriter<std::fs::File>,
    columns: Vec<String>,
}

impl Series {
    /// Create the file with a header.
    pub fn create(path: &Path, columns: Vec<String>) -> std::io::Result<Self> {
        let mut file = std::io::BufWriter::new(std::fs::File::create(path)?);
        writeln!(file, "{}", columns.join(","))?;
        Ok(Self { file, columns })
    }
    /// Column names.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }
    /// Write one row (same order as the columns).
    pub fn row(&mut self, values: &[f64]) -> std::io::Result<()> {
        if let Some(e) = crate::io::injected_full_disk() {
            return Err(e);
        }
        let line: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
        writeln!(self.file, "{}", line.join(","))?;
        self.file.flush()
    }
}
