//! The short plain-text summary printed at the end of a run, and the `summary.json` value
//! helpers shared with the HTML report.

use serde_json::Value;
use std::path::Path;

/// The contact-angle keys of `summary.json` and how to name them.
pub(crate) const ANGLE_KEYS: [(&str, &str); 3] = [
    ("contact_angle_half_deg", "θ/2"),
    ("contact_angle_fit_deg", "fit"),
    ("contact_angle_volume_deg", "volume"),
];

/// A finite number at a path of object keys, e.g. `["particles", "fluid"]`.
pub(crate) use crate::plot::json_number as num;

/// A string at a top-level key.
pub(crate) fn text<'a>(v: &'a Value, key: &str) -> Option<&'a str> {
    v.get(key)?.as_str()
}

/// An integer-like count as text, or `?`.
pub(crate) fn count(v: &Value, keys: &[&str]) -> String {
    num(v, keys).map_or_else(|| "?".into(), |x| format!("{x:.0}"))
}

/// Seconds with a sensible precision (`1.500e-2 s`, `24.1 s`).
pub(crate) fn seconds(s: f64) -> String {
    if s != 0.0 && s.abs() < 0.1 {
        format!("{s:.3e} s")
    } else {
        format!("{s:.1} s")
    }
}

/// A path for a shell command line, quoted when it has characters a shell would split on.
fn shell_path(p: &Path) -> String {
    let s = p.display().to_string();
    if s.chars()
        .all(|c| c.is_ascii_alphanumeric() || "/._-+:@%".contains(c))
    {
        s
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

/// A short multi-line summary of a finished (or stopped) run for the terminal: particles,
/// steps and times, final contact angles next to the Young angle, where the files are.
/// Missing keys are left out (or shown as `?`), never a panic.
pub fn human_summary(summary_json: &Value, run_dir: &Path) -> String {
    let v = summary_json;
    let mut out = format!(
        "{}: {}\n",
        text(v, "scenario").unwrap_or("run"),
        text(v, "status").unwrap_or("unknown status")
    );
    if let Some(m) = text(v, "message") {
        out += &format!("  {m}\n");
    }
    let mut line = |label: &str, value: String| out += &format!("  {label:<14} {value}\n");
    let p = |k: &str| count(v, &["particles", k]);
    let mut particles = format!(
        "{} fluid / {} wall / {} dummy",
        p("fluid"),
        p("wall"),
        p("dummy")
    );
    if let (Some(end), Some(removed)) = (
        num(v, &["particles", "fluid_final"]),
        num(v, &["particles", "removed"]),
    ) {
        particles += &format!(" ({end:.0} fluid at the end, {removed:.0} removed)");
    }
    line("particles", particles);
    let mut steps = count(v, &["steps"]);
    if let Some(t) = num(v, &["sim_time_s"]) {
        steps += &format!(", {} simulated", seconds(t));
    }
    if let Some(w) = num(v, &["wall_time_s"]) {
        steps += &format!(" in {} wall", seconds(w));
    }
    if let Some(ms) = num(v, &["ms_per_step", "median"]) {
        steps += &format!(" ({ms:.2} ms/step median)");
    }
    line("steps", steps);
    let cost: Vec<String> = [
        num(v, &["ppe_iterations", "mean"])
            .map(|i| format!("{i:.1} PPE iterations per step (mean)")),
        num(v, &["peak_memory_mb"]).map(|m| format!("peak memory {m:.0} MB")),
    ]
    .into_iter()
    .flatten()
    .collect();
    if !cost.is_empty() {
        line("cost", cost.join(", "));
    }
    let angles: Vec<String> = ANGLE_KEYS
        .iter()
        .filter_map(|(k, name)| num(v, &[k]).map(|a| format!("{name} {a:.1}°")))
        .collect();
    let young = reference_angles(v);
    match (angles.is_empty(), young) {
        (false, Some(y)) => line("contact angle", format!("{}  (vs {y})", angles.join(", "))),
        (false, None) => line("contact angle", angles.join(", ")),
        (true, Some(y)) => line("contact angle", format!("not measured  ({y})")),
        (true, None) => {}
    }
    if let Some(e) = energy_line(v) {
        line("energy", e);
    }
    let d = run_dir;
    line(
        "frames",
        format!(
            "{}  (open {} in ParaView)",
            d.join("frames").display(),
            d.join("run.pvd").display()
        ),
    );
    line("series", d.join("series.csv").display().to_string());
    line("summary", d.join("summary.json").display().to_string());
    line("report", format!("nureru report {}", shell_path(d)));
    out
}

/// The energy budget in one line: the peak kinetic energy against the most the drop can
/// release, and what exceeding it means.
fn energy_line(v: &Value) -> Option<String> {
    let e = |k: &str| num(v, &["energy_budget", k]);
    let (peak, bound, ratio) = (
        e("kinetic_peak_j")?,
        e("release_bound_j")?,
        e("kinetic_peak_ratio")?,
    );
    let verdict = if ratio > 1.0 {
        "above it: forces did work that no surface energy paid for"
    } else {
        "within it"
    };
    let mut line = format!(
        "peak kinetic {peak:.2e} J = {ratio:.2}× the {bound:.2e} J the drop can release; {verdict}"
    );
    if let Some(w) = e("surface_work_ratio") {
        line += &format!("; surface-force work {w:.2}×");
    }
    Some(line)
}

/// "Young Y°", or for a `kondo` run given another angle "prescribed P°, Young Y°": the
/// angles a run's measured ones are compared with.
fn reference_angles(v: &Value) -> Option<String> {
    let young = num(v, &["young_angle_deg"]);
    let prescribed = num(v, &["prescribed_angle_deg"]).filter(|p| young != Some(*p));
    match (prescribed, young) {
        (Some(p), Some(y)) => Some(format!("prescribed {p:.1}°, Young {y:.1}°")),
        (Some(p), None) => Some(format!("prescribed {p:.1}°")),
        (None, Some(y)) => Some(format!("Young {y:.1}°")),
        (None, None) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Value {
        serde_json::json!({
            "scenario": "droplet-paper",
            "status": "completed",
            "particles": {"fluid": 2222, "wall": 10000, "dummy": 30000, "fluid_final": 2220, "removed": 2},
            "steps": 1500,
            "sim_time_s": 0.015,
            "wall_time_s": 24.0979,
            "ms_per_step": {"mean": 16.0, "median": 16.355, "max": 31.0},
            "contact_angle_half_deg": 85.24,
            "contact_angle_fit_deg": 84.06,
            "contact_angle_volume_deg": null,
            "young_angle_deg": 90.0,
            "some_future_key": [1, 2]
        })
    }

    /// A `kondo` run given an angle other than its solid's Young angle is compared with both;
    /// one whose prescribed angle is the Young angle only with the Young angle.
    #[test]
    fn kondo_runs_name_the_prescribed_angle() {
        let line = |v: Value| {
            human_summary(&v, Path::new("r"))
                .lines()
                .nth(3)
                .map(String::from)
        };
        let mut v = sample();
        v["prescribed_angle_deg"] = serde_json::json!(60.0);
        assert_eq!(
            line(v).as_deref(),
            Some("  contact angle  θ/2 85.2°, fit 84.1°  (vs prescribed 60.0°, Young 90.0°)")
        );
        let mut v = sample();
        v["prescribed_angle_deg"] = serde_json::json!(90.0);
        assert_eq!(
            line(v).as_deref(),
            Some("  contact angle  θ/2 85.2°, fit 84.1°  (vs Young 90.0°)")
        );
    }

    #[test]
    fn summary_has_counts_times_angles_and_paths() {
        let s = human_summary(&sample(), Path::new("/tmp/runs/drop"));
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines[0], "droplet-paper: completed");
        assert_eq!(
            lines[1],
            "  particles      2222 fluid / 10000 wall / 30000 dummy (2220 fluid at the end, 2 removed)"
        );
        assert_eq!(
            lines[2],
            "  steps          1500, 1.500e-2 s simulated in 24.1 s wall (16.36 ms/step median)"
        );
        // The volume angle was not measurable (NaN is written as null): left out.
        assert_eq!(
            lines[3],
            "  contact angle  θ/2 85.2°, fit 84.1°  (vs Young 90.0°)"
        );
        assert!(lines[4].contains("/tmp/runs/drop/frames") && lines[4].contains("run.pvd"));
        assert!(
            s.contains("/tmp/runs/drop/series.csv") && s.contains("/tmp/runs/drop/summary.json")
        );
        assert_eq!(
            *lines.last().unwrap(),
            "  report         nureru report /tmp/runs/drop"
        );
        assert_eq!(lines.len(), 8);
    }

    #[test]
    fn energy_line_says_whether_the_peak_is_within_the_bound() {
        let mut v = sample();
        v["energy_budget"] = serde_json::json!({
            "kinetic_peak_j": 1.06e-6, "release_bound_j": 5.2e-8, "kinetic_peak_ratio": 20.4,
            "surface_work_ratio": 67.0
        });
        let s = human_summary(&v, Path::new("r"));
        assert!(
            s.contains("  energy         peak kinetic 1.06e-6 J = 20.40× the 5.20e-8 J the drop can release; above it"),
            "{s}"
        );
        assert!(s.contains("; surface-force work 67.00×\n"), "{s}");
        v["energy_budget"]["kinetic_peak_ratio"] = serde_json::json!(0.53);
        assert!(
            human_summary(&v, Path::new("r"))
                .contains("0.53× the 5.20e-8 J the drop can release; within it")
        );
    }

    #[test]
    fn missing_keys_are_left_out_and_odd_paths_quoted() {
        let v = serde_json::json!({"scenario": "x", "status": "diverged", "message": "blew up at step 7"});
        let s = human_summary(&v, Path::new("/tmp/my runs/x"));
        assert!(s.starts_with("x: diverged\n  blew up at step 7\n"), "{s}");
        assert!(s.contains("? fluid / ? wall / ? dummy"), "{s}");
        assert!(!s.contains("contact angle"), "{s}");
        assert!(s.contains("nureru report '/tmp/my runs/x'"), "{s}");
        // Not an object at all: still a summary, no panic.
        let s = human_summary(&Value::Null, Path::new("r"));
        assert!(s.starts_with("run: unknown status"));
    }
}
