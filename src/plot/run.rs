//! The plots of one run (`RUN_DIR/plots/*.png` from `series.csv`) and the contact-angle
//! sweep chart.

use super::{LinePlot, PlotError, Series, SeriesKind, SeriesTable, line_plot};
use std::path::{Path, PathBuf};

/// Size of the run and sweep plots (width, height) in pixels.
pub const PLOT_SIZE: (u32, u32) = (900, 600);

/// Contact-angle columns of `series.csv` and their legend names.
const ANGLE_COLUMNS: [(&str, &str); 3] = [
    ("contact_angle_half_deg", "θ/2 method"),
    ("contact_angle_fit_deg", "circle fit"),
    ("contact_angle_volume_deg", "from volume"),
];

/// Write the plots of `RUN_DIR/series.csv` into `RUN_DIR/plots/` and return their paths.
///
/// `step` and `time_s` are required; every other column is optional and plotted when it has
/// at least one finite value: contact angles (with the Young angle of `summary.json` as a
/// dashed line, when present), kinetic energy (log y when it spans over two decades), the
/// energy budget of a drop on a plate, maximum speed, PPE iterations and wall time per step.
pub fn plot_run(run_dir: &Path) -> Result<Vec<PathBuf>, PlotError> {
    check_run_dir(run_dir)?;
    let csv = run_dir.join("series.csv");
    let table = SeriesTable::read(&csv)?;
    table.require("step")?;
    let t = table.require("time_s")?.to_vec();
    let out = run_dir.join("plots");
    std::fs::create_dir_all(&out).map_err(|source| PlotError::Io {
        path: out.clone(),
        source,
    })?;
    let mut written = Vec::new();
    let mut emit = |name: &str, plot: LinePlot| -> Result<(), PlotError> {
        let path = out.join(name);
        line_plot(&plot, &path)?;
        written.push(path);
        Ok(())
    };
    let base = |title: &str, y_label: &str| LinePlot {
        title: Some(title.into()),
        x_label: "time [s]".into(),
        y_label: y_label.into(),
        ..LinePlot::default()
    };

    let mut angles: Vec<Series> = ANGLE_COLUMNS
        .iter()
        .filter_map(|(col, name)| table.pairs(&t, col).map(|p| Series::line(name, p)))
        .collect();
    if !angles.is_empty() {
        if let Some(young) = young_angle(run_dir) {
            let (t0, t1) = finite_extent(&t).unwrap_or((0.0, 1.0));
            angles.push(Series {
                name: format!("Young angle ({young:.1}°)"),
                points: vec![(t0, young), (t1, young)],
                kind: SeriesKind::Dashed,
            });
        }
        let mut plot = base("Contact angle", "contact angle [°]");
        plot.series = angles;
        emit("contact_angle.png", plot)?;
    }
    if let Some(p) = table.pairs(&t, "kinetic_energy_j") {
        let mut plot = base("Kinetic energy", "kinetic energy [J]");
        plot.log_y = wants_log(&p);
        plot.series = vec![Series::line("kinetic energy", p)];
        emit("kinetic_energy.png", plot)?;
    }
    // The energy budget (run::energy): kinetic energy and the surface force's cumulative
    // work against the most the drop can release.
    if let (Some(ke), Some(work)) = (
        table.pairs(&t, "kinetic_energy_j"),
        table.pairs(&t, "surface_work_j"),
    ) {
        let mut plot = base("Energy budget", "energy [J]");
        let all: Vec<(f64, f64)> = ke.iter().chain(&work).copied().collect();
        plot.log_y = wants_log(&all);
        plot.series = vec![
            Series::line("kinetic energy", ke),
            Series::line("surface-force work (cumulative)", work),
        ];
        if let Some(b) = summary_number(run_dir, &["energy_budget", "release_bound_j"]) {
            let (t0, t1) = finite_extent(&t).unwrap_or((0.0, 1.0));
            plot.series.push(Series {
                name: format!("energy the drop can release ({b:.2e} J)"),
                points: vec![(t0, b), (t1, b)],
                kind: SeriesKind::Dashed,
            });
        }
        emit("energy_budget.png", plot)?;
    }
    if let Some(p) = table.pairs(&t, "max_speed_m_s") {
        let mut plot = base("Maximum particle speed", "max speed [m/s]");
        plot.series = vec![Series::line("max speed", p)];
        emit("max_speed.png", plot)?;
    }
    if let Some(p) = table.pairs(&t, "ppe_iterations") {
        let mut plot = base("Pressure solver iterations", "PCG iterations per step");
        plot.series = vec![Series::line("PPE iterations", p)];
        emit("ppe_iterations.png", plot)?;
    }
    if let Some(p) = table.pairs(&t, "ms_step") {
        let mut plot = base("Wall time per step", "ms / step");
        plot.series = vec![Series::line("ms / step", p)];
        emit("ms_per_step.png", plot)?;
    }
    Ok(written)
}

/// An error unless `run_dir` is an existing directory.
pub fn check_run_dir(run_dir: &Path) -> Result<(), PlotError> {
    if run_dir.is_dir() {
        return Ok(());
    }
    let why = if run_dir.exists() {
        "not a directory (expected a run directory written by `nureru run`)"
    } else {
        "no such run directory"
    };
    Err(PlotError::Io {
        path: run_dir.to_path_buf(),
        source: std::io::Error::new(std::io::ErrorKind::NotFound, why),
    })
}

/// One case of a contact-angle sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// Wetting model name (e.g. `natsume`, `kondo`); one marker series per model.
    pub model: String,
    /// Theoretical (Young) angle [°].
    pub young_deg: f64,
    /// Measured equilibrium angle [°]; NaN when not measurable (left out).
    pub measured_deg: f64,
}

/// Measured against theoretical angle, one marker colour per model (in order of first
/// appearance), with the y = x line; both axes 0–180°. `start`, when given, ends the title
/// (where the drops started from, e.g. "from Young caps").
pub fn sweep_plot(
    points: &[SweepPoint],
    start: Option<&str>,
    path: &Path,
) -> Result<(), PlotError> {
    let mut series: Vec<Series> = Vec::new();
    for p in points {
        let i = match series.iter().position(|s| s.name == p.model) {
            Some(i) => i,
            None => {
                series.push(Series::points(&p.model, Vec::new()));
                series.len() - 1
            }
        };
        series[i].points.push((p.young_deg, p.measured_deg));
    }
    let plot = LinePlot {
        title: Some(match start {
            Some(from) => format!("Contact angle: measured vs Young, {from}"),
            None => "Contact angle: measured vs Young".into(),
        }),
        x_label: "Young (theoretical) angle [°]".into(),
        y_label: "measured angle [°]".into(),
        series,
        identity_line: true,
        x_range: Some((0.0, 180.0)),
        y_range: Some((0.0, 180.0)),
        size: (800, 800),
        ..LinePlot::default()
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| PlotError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
    }
    line_plot(&plot, path)
}

/// The Young angle from `summary.json`, if the file and key exist.
fn young_angle(run_dir: &Path) -> Option<f64> {
    summary_number(run_dir, &["young_angle_deg"])
}

/// A finite number of `summary.json` at a path of keys, if the file and keys exist.
fn summary_number(run_dir: &Path, keys: &[&str]) -> Option<f64> {
    let text = std::fs::read_to_string(run_dir.join("summary.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    json_number(&v, keys)
}

/// A finite number at a path of object keys of a JSON value, e.g. `["particles", "fluid"]`.
pub(crate) fn json_number(v: &serde_json::Value, keys: &[&str]) -> Option<f64> {
    keys.iter()
        .try_fold(v, |v, k| v.get(k))?
        .as_f64()
        .filter(|x| x.is_finite())
}

fn finite_extent(v: &[f64]) -> Option<(f64, f64)> {
    let mut it = v.iter().copied().filter(|x| x.is_finite());
    let first = it.next()?;
    Some(it.fold((first, first), |(lo, hi), x| (lo.min(x), hi.max(x))))
}

/// Log scale when the positive values span more than two decades and at most a few values
/// (such as the zero at the start from rest) would be left out.
fn wants_log(p: &[(f64, f64)]) -> bool {
    let finite: Vec<f64> = p.iter().map(|q| q.1).filter(|y| y.is_finite()).collect();
    let positive: Vec<f64> = finite.iter().copied().filter(|&y| y > 0.0).collect();
    let Some((lo, hi)) = finite_extent(&positive) else {
        return false;
    };
    let dropped = finite.len() - positive.len();
    hi / lo > 100.0 && dropped * 20 <= finite.len().max(1)
}

#[cfg(test)]
mod tests {
    use super::wants_log;

    #[test]
    fn log_only_for_wide_positive_ranges() {
        let wide: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, 10f64.powi(-i / 10))).collect();
        assert!(wants_log(&wide));
        let narrow: Vec<(f64, f64)> = (0..50).map(|i| (i as f64, 1.0 + i as f64)).collect();
        assert!(!wants_log(&narrow));
        // One zero (start from rest) among 50 is fine; many zeros are not.
        let mut one_zero = wide.clone();
        one_zero[0].1 = 0.0;
        assert!(wants_log(&one_zero));
        let many_zero: Vec<(f64, f64)> = wide
            .iter()
            .map(|&(x, y)| (x, if x < 10.0 { 0.0 } else { y }))
            .collect();
        assert!(!wants_log(&many_zero));
    }
}
