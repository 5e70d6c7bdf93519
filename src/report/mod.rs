//! The run report: `RUN_DIR/report.html`, one self-contained page (images inlined as data
//! URIs, inline CSS, no JavaScript) with the summary figures, the plots, the rendered
//! pictures and the scenario; and the plain-text end-of-run summary ([`human_summary`]).

mod html;
pub(crate) mod text;

pub use html::escape;
pub use text::human_summary;

use crate::plot::{self, PlotError};
use serde_json::Value;
use std::path::{Path, PathBuf};
use text::{ANGLE_KEYS, count, num, seconds};

/// Why the report could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// `summary.json` is not valid JSON (or not an object).
    #[error("{}: {message}", path.display())]
    Json {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// Making the plots failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// Writing `report.html` failed.
    #[error(transparent)]
    Write(#[from] crate::io::IoError),
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> ReportError + '_ {
    move |source| ReportError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Read `RUN_DIR/summary.json` as a JSON object (unknown keys are kept).
pub fn read_summary(run_dir: &Path) -> Result<Value, ReportError> {
    let path = run_dir.join("summary.json");
    let text = std::fs::read_to_string(&path).map_err(io_err(&path))?;
    let v: Value = serde_json::from_str(&text).map_err(|e| ReportError::Json {
        path: path.clone(),
        message: format!("not valid JSON: {e}"),
    })?;
    if !v.is_object() {
        return Err(ReportError::Json {
            path,
            message: "expected a JSON object".into(),
        });
    }
    let mut v = v;
    mark_abandoned(run_dir, &mut v);
    Ok(v)
}

/// A summary still at `running` whose process is gone (its `pid` is not alive, or it has
/// none) was abandoned: killed, crashed or stopped by an uncaught signal. Its status is
/// shown as `abandoned`, with the frames the run left. Without `/proc` (not Linux) a
/// process cannot be looked up and the status is left as it is.
fn mark_abandoned(run_dir: &Path, v: &mut Value) {
    if v.get("status").and_then(Value::as_str) != Some("running") {
        return;
    }
    let proc_fs = Path::new("/proc");
    if !proc_fs.join("self").exists() {
        return;
    }
    let pid = v.get("pid").and_then(Value::as_u64);
    if pid.is_some_and(|p| proc_fs.join(p.to_string()).exists()) {
        return;
    }
    let frames = std::fs::read_dir(run_dir.join(crate::io::outdir::FRAMES_DIR))
        .map(|d| {
            d.filter_map(Result::ok)
                .filter(|e| {
                    let n = e.file_name();
                    let n = n.to_string_lossy();
                    n.starts_with("fluid_") && n.ends_with(".vtu")
                })
                .count()
        })
        .unwrap_or(0);
    let who = pid.map_or_else(|| "its process".to_string(), |p| format!("its process {p}"));
    v["status"] = Value::from("abandoned");
    v["message"] = Value::from(format!(
        "summary.json still said `running`, but {who} is gone (killed or crashed): the \
         steps and statistics are those of the start; the run left {frames} fluid frame(s) \
         in frames/"
    ));
}

/// Write `RUN_DIR/report.html` and return its path. Makes the plots first when
/// `RUN_DIR/plots/` has no PNG (see [`plot::plot_run`]).
pub fn write_report(run_dir: &Path) -> Result<PathBuf, ReportError> {
    plot::check_run_dir(run_dir)?;
    let summary = read_summary(run_dir)?;
    let plots_dir = run_dir.join("plots");
    if pngs(&plots_dir)?.is_empty() {
        plot::plot_run(run_dir)?;
    }
    let page = render(run_dir, &summary)?;
    let out = run_dir.join("report.html");
    crate::io::write_atomic(&out, page.as_bytes())?;
    Ok(out)
}

/// The report page for a run directory and its parsed summary.
pub fn render(run_dir: &Path, summary: &Value) -> Result<String, ReportError> {
    let v = summary;
    let name = text::text(v, "scenario").unwrap_or("run");
    let status = text::text(v, "status").unwrap_or("unknown");
    let mut body = String::new();
    if let Some(m) = text::text(v, "message") {
        body += &format!("<p class=\"message\">{}</p>\n", escape(m));
    }
    body += &html::section(
        "summary",
        "Summary",
        &html::key_value_table("summary-table", &summary_rows(v)),
    );
    let mut notes = Vec::new();
    let mut plots = String::new();
    for p in ordered_plots(pngs(&run_dir.join("plots"))?) {
        plots += &figure(&p, &caption_of(&p), false, &mut notes)?;
    }
    let mut pictures = String::new();
    for (p, caption) in latest_renders(&run_dir.join("render"))? {
        pictures += &figure(&p, &caption, true, &mut notes)?;
    }
    let figs = |html: String, none: &str| {
        if html.is_empty() {
            format!("<p class=\"note\">{none}</p>\n")
        } else {
            format!("<div class=\"figs\">\n{html}</div>\n")
        }
    };
    body += &html::section(
        "plots",
        "Plots",
        &figs(plots, "No plots (series.csv has no plottable columns)."),
    );
    let mut pics = figs(
        pictures,
        "No pictures in render/ (make them with <code>nureru render</code>).",
    );
    for n in notes {
        pics += &format!("<p class=\"note\">{}</p>\n", escape(&n));
    }
    body += &html::section("pictures", "Pictures (latest frame per view)", &pics);
    body += &details(v);

    let toml_path = run_dir.join("scenario.toml");
    let scenario = match std::fs::read_to_string(&toml_path) {
        Ok(t) => format!("<pre id=\"scenario-toml\">{}</pre>\n", escape(&t)),
        Err(e) => format!(
            "<p class=\"note\">{}: {e}</p>\n",
            escape(&toml_path.display().to_string())
        ),
    };
    body += &html::section("scenario", "Scenario (scenario.toml)", &scenario);
    let version = text::text(v, "version").unwrap_or("?");
    Ok(html::page(
        &format!("nureru run report: {name}"),
        &format!("Run directory {}", run_dir.display()),
        status,
        &body,
        &format!(
            "Written by nureru {version} from summary.json, series.csv and the PNGs of the run directory."
        ),
    ))
}

/// The rows of the summary table.
fn summary_rows(v: &Value) -> Vec<(String, String)> {
    let mut rows: Vec<(String, String)> = Vec::new();
    let mut add = |k: &str, val: String| rows.push((k.to_string(), val));
    add("Status", text::text(v, "status").unwrap_or("?").to_string());
    let p = |k: &str| count(v, &["particles", k]);
    add(
        "Particles",
        format!(
            "{} fluid / {} wall / {} dummy",
            p("fluid"),
            p("wall"),
            p("dummy")
        ),
    );
    if num(v, &["particles", "fluid_final"]).is_some() {
        add(
            "Fluid particles at the end",
            format!("{} ({} removed)", p("fluid_final"), p("removed")),
        );
    }
    add("Steps", count(v, &["steps"]));
    let opt = |keys: &[&str], f: &dyn Fn(f64) -> String| num(v, keys).map_or("?".into(), f);
    add("Simulated time", opt(&["sim_time_s"], &seconds));
    add("Wall time", opt(&["wall_time_s"], &seconds));
    add(
        "Wall time per step",
        opt(&["ms_per_step", "median"], &|m| {
            let extra = match (
                num(v, &["ms_per_step", "mean"]),
                num(v, &["ms_per_step", "max"]),
            ) {
                (Some(a), Some(b)) => format!(" (mean {a:.2}, max {b:.2})"),
                _ => String::new(),
            };
            format!("{m:.2} ms median{extra}")
        }),
    );
    if let Some(mb) = num(v, &["peak_memory_mb"]) {
        add("Peak memory", format!("{mb:.0} MB"));
    }
    if let Some(mean) = num(v, &["ppe_iterations", "mean"]) {
        let med = opt(&["ppe_iterations", "median"], &|x| format!("{x:.0}"));
        let max = opt(&["ppe_iterations", "max"], &|x| format!("{x:.0}"));
        add(
            "PPE iterations per step",
            format!("{mean:.1} mean, {med} median, {max} max"),
        );
    }
    if let Some(t) = num(v, &["threads"]) {
        add("Threads", format!("{t:.0}"));
    }
    let young = num(v, &["young_angle_deg"]);
    for (key, name) in ANGLE_KEYS {
        if let Some(a) = num(v, &[key]) {
            let diff = young.map_or(String::new(), |y| format!(" ({:+.1}° from Young)", a - y));
            add(
                &format!("Contact angle, {name} method"),
                format!("{a:.1}°{diff}"),
            );
        }
    }
    if let Some(y) = young {
        add("Young angle", format!("{y:.1}°"));
    }
    if let Some(p) = num(v, &["prescribed_angle_deg"]) {
        add("Prescribed angle (kondo, eq. 6)", format!("{p:.1}°"));
    }
    rows
}

const KNOWN_KEYS: [&str; 22] = [
    "scenario",
    "status",
    "message",
    "particles",
    "steps",
    "sim_time_s",
    "wall_time_s",
    "ms_per_step",
    "phase_ms_per_step",
    "peak_memory_mb",
    "ppe_iterations",
    "ppe_rows_mean",
    "neighbour_searches",
    "threads",
    "stability",
    "final_state",
    "version",
    "contact_angle_half_deg",
    "contact_angle_fit_deg",
    "contact_angle_volume_deg",
    "young_angle_deg",
    "prescribed_angle_deg",
];

/// Final state, other measurements, time per phase and stability limits, where present.
fn details(v: &Value) -> String {
    let mut out = String::new();
    let mut rows: Vec<Vec<String>> = Vec::new();
    if let Some(obj) = v.get("final_state").and_then(Value::as_object) {
        for (k, x) in obj {
            rows.push(vec![format!("final {k}"), value_text(x)]);
        }
    }
    if let Some(obj) = v.as_object() {
        for (k, x) in obj
            .iter()
            .filter(|(k, _)| !KNOWN_KEYS.contains(&k.as_str()))
        {
            if x.is_number() || x.is_string() || x.is_boolean() {
                rows.push(vec![k.clone(), value_text(x)]);
            }
        }
    }
    if !rows.is_empty() {
        out += &html::section(
            "measurements",
            "Final state and measurements",
            &html::grid_table("measurements-table", &["quantity", "value"], &rows),
        );
    }
    if let Some(obj) = v.get("phase_ms_per_step").and_then(Value::as_object) {
        // `explicit_*` keys are parts of `explicit`, not phases of their own.
        let total: f64 = obj
            .iter()
            .filter(|(k, _)| !k.starts_with("explicit_"))
            .filter_map(|(_, x)| x.as_f64())
            .sum();
        let rows: Vec<Vec<String>> = obj
            .iter()
            .filter_map(|(k, x)| {
                let ms = x.as_f64()?;
                let share = if total > 0.0 { 100.0 * ms / total } else { 0.0 };
                Some(vec![k.clone(), format!("{ms:.3}"), format!("{share:.1}")])
            })
            .collect();
        if !rows.is_empty() {
            out += &html::section(
                "phases",
                "Wall time per step by phase",
                &html::grid_table(
                    "phase-table",
                    &["phase", "ms / step (mean)", "share [%]"],
                    &rows,
                ),
            );
        }
    }
    if let Some(list) = v.get("stability").and_then(Value::as_array) {
        let rows: Vec<Vec<String>> = list
            .iter()
            .map(|l| {
                let f = |k: &str| l.get(k).map(value_text).unwrap_or_default();
                vec![f("name"), f("dt_max_s"), f("formula")]
            })
            .collect();
        if !rows.is_empty() {
            out += &html::section(
                "stability",
                "Time-step limits checked before the run",
                &html::grid_table("stability-table", &["limit", "dt max [s]", "from"], &rows),
            );
        }
    }
    out
}

fn value_text(x: &Value) -> String {
    match x {
        Value::Number(n) => match n.as_f64() {
            Some(f) if n.is_f64() => {
                if f == 0.0 || (1e-3..1e5).contains(&f.abs()) {
                    let t = format!("{f:.6}");
                    t.trim_end_matches('0').trim_end_matches('.').to_string()
                } else {
                    format!("{f:.4e}")
                }
            }
            _ => n.to_string(),
        },
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// The PNG files directly in `dir` (none if it does not exist), sorted by name.
fn pngs(dir: &Path) -> Result<Vec<PathBuf>, ReportError> {
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(io_err(dir)(e)),
    };
    let mut out = Vec::new();
    for entry in entries {
        let p = entry.map_err(io_err(dir))?.path();
        let is_png = p.extension().is_some_and(|e| e.eq_ignore_ascii_case("png"));
        if is_png && p.is_file() {
            out.push(p);
        }
    }
    out.sort();
    Ok(out)
}

const PLOT_ORDER: [&str; 6] = [
    "contact_angle",
    "kinetic_energy",
    "energy_budget",
    "max_speed",
    "ppe_iterations",
    "ms_per_step",
];

fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The run plots in a reading order (known ones first), then any others by name.
fn ordered_plots(mut v: Vec<PathBuf>) -> Vec<PathBuf> {
    v.sort_by_key(|p| {
        let s = stem(p);
        (
            PLOT_ORDER
                .iter()
                .position(|k| *k == s)
                .unwrap_or(PLOT_ORDER.len()),
            s,
        )
    });
    v
}

fn caption_of(p: &Path) -> String {
    stem(p).replace('_', " ")
}

/// The newest picture per view in `render/`: `VIEW_NNNNNN.png` keeps the largest `NNNNNN`
/// per `VIEW`; a name without a frame number is its own view.
fn latest_renders(dir: &Path) -> Result<Vec<(PathBuf, String)>, ReportError> {
    let mut best: std::collections::BTreeMap<String, (Option<u64>, PathBuf)> = Default::default();
    for p in pngs(dir)? {
        let s = stem(&p);
        let (view, frame) = match s.rsplit_once('_') {
            Some((view, n)) if !view.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) => {
                (view.to_string(), n.parse::<u64>().ok())
            }
            _ => (s.clone(), None),
        };
        let newer = best.get(&view).is_none_or(|(f, _)| frame > *f);
        if newer {
            best.insert(view, (frame, p));
        }
    }
    Ok(best
        .into_iter()
        .map(|(view, (frame, p))| {
            let caption = match frame {
                Some(f) => format!("{view} view, frame {f}"),
                None => view.replace('_', " "),
            };
            (p, caption)
        })
        .collect())
}

/// An inlined figure, or a note when the file is not a PNG (so the page never shows a
/// broken image).
fn figure(
    p: &Path,
    caption: &str,
    captioned: bool,
    notes: &mut Vec<String>,
) -> Result<String, ReportError> {
    let bytes = std::fs::read(p).map_err(io_err(p))?;
    if !bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        notes.push(format!("Left out {}: not a PNG file.", p.display()));
        return Ok(String::new());
    }
    Ok(html::png_figure(&bytes, caption, captioned))
}
