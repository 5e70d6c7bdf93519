//! The HTML run report: its contents on a fake run directory, its errors, and how headless
//! Chromium shows it (skipped, with a message, where no Chromium is installed).

use base64::Engine;
use nureru::plot::{LinePlot, Series, line_plot};
use nureru::report::{read_summary, write_report};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn tmp_dir(tag: &str) -> PathBuf {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_nanos();
    let d = std::env::temp_dir().join(format!(
        "nureru-report-{tag}-{}-{nanos}",
        std::process::id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

const SUMMARY: &str = r#"{
  "scenario": "drop <b>&</b>",
  "status": "completed",
  "particles": {"fluid": 2222, "wall": 10000, "dummy": 30000, "fluid_final": 2222, "removed": 0},
  "steps": 400,
  "sim_time_s": 0.004,
  "wall_time_s": 6.5,
  "ms_per_step": {"mean": 16.1, "median": 15.87, "max": 31.0},
  "phase_ms_per_step": {"neighbours": 6.0, "solve": 4.0},
  "peak_memory_mb": 24.7,
  "ppe_iterations": {"mean": 22.9, "median": 23.0, "max": 24.0},
  "threads": 2,
  "stability": [{"name": "Courant", "dt_max_s": 1.4e-4, "formula": "0.2 l0 / U"}],
  "final_state": {"kinetic_energy_j": 3.4e-9},
  "contact_angle_half_deg": 85.24,
  "contact_angle_fit_deg": 83.9,
  "young_angle_deg": 90.0,
  "a_future_key": 1.25,
  "version": "0.1.0"
}"#;

/// A run directory as `nureru run` + `nureru render` would leave it: series.csv,
/// summary.json, scenario.toml and three render PNGs (two frames of the side view).
fn fake_run(tag: &str) -> PathBuf {
    let dir = tmp_dir(tag);
    let mut csv = String::from(
        "step,time_s,kinetic_energy_j,ppe_iterations,ms_step,contact_angle_half_deg\n",
    );
    for i in 0..=40 {
        let t = i as f64 * 1e-4;
        let angle = if i < 3 {
            String::new()
        } else {
            format!("{:.3}", 85.0 + 25.0 * (-(i as f64) / 8.0).exp())
        };
        csv += &format!(
            "{},{t},{},{},{},{angle}\n",
            i * 10,
            3e-9 * (1.0 - (-(i as f64) / 6.0).exp()),
            21 + i % 4,
            15.0 + (i % 5) as f64
        );
    }
    std::fs::write(dir.join("series.csv"), csv).unwrap();
    std::fs::write(dir.join("summary.json"), SUMMARY).unwrap();
    std::fs::write(
        dir.join("scenario.toml"),
        "name = \"drop\"\n[numerics]\nl0 = 1.0e-4 # <spacing> & more\n",
    )
    .unwrap();
    std::fs::create_dir_all(dir.join("render")).unwrap();
    for (name, slope) in [
        ("side_000010", 1.0),
        ("side_000040", -1.0),
        ("oblique_000040", 2.0),
    ] {
        let plot = LinePlot {
            title: Some(name.into()),
            series: vec![Series::line(name, vec![(0.0, 0.0), (1.0, slope)])],
            size: (400, 300),
            ..LinePlot::default()
        };
        line_plot(&plot, &dir.join(format!("render/{name}.png"))).unwrap();
    }
    dir
}

/// The base64 payloads of the page's data-URI images.
fn data_uris(html: &str) -> Vec<Vec<u8>> {
    html.split("src=\"data:image/png;base64,")
        .skip(1)
        .map(|rest| {
            let b64 = &rest[..rest.find('"').unwrap()];
            base64::engine::general_purpose::STANDARD
                .decode(b64)
                .unwrap()
        })
        .collect()
}

fn png_size(bytes: &[u8]) -> (u32, u32) {
    let reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let info = reader.info();
    (info.width, info.height)
}

#[test]
fn report_is_self_contained_with_escaped_text_tables_and_pictures() {
    let dir = fake_run("contents");
    let out = write_report(&dir).unwrap();
    assert_eq!(out, dir.join("report.html"));
    let html = std::fs::read_to_string(&out).unwrap();

    // Four plots (contact angle, kinetic energy, PPE iterations, ms/step) made on the way,
    // then the latest side and oblique pictures: six inlined PNGs, nothing linked.
    let images = data_uris(&html);
    let sizes: Vec<(u32, u32)> = images.iter().map(|b| png_size(b)).collect();
    assert_eq!(
        sizes,
        [
            (900, 600),
            (900, 600),
            (900, 600),
            (900, 600),
            (400, 300),
            (400, 300)
        ]
    );
    assert_eq!(html.matches("<img ").count(), 6);
    assert!(!html.contains("src=\"file:") && !html.contains("<script"));
    let first_plot = html.find("alt=\"contact angle\"").unwrap();
    assert!(first_plot < html.find("alt=\"kinetic energy\"").unwrap());
    assert!(
        !html.contains("contact angle</figcaption>"),
        "plots carry their own title"
    );
    assert!(html.contains("<figcaption>side view, frame 40</figcaption>"));
    assert!(html.contains("side view, frame 40") && html.contains("oblique view, frame 40"));
    assert!(
        !html.contains("frame 10"),
        "older side frame must be left out"
    );

    // Text is escaped everywhere: title, heading and the scenario TOML.
    assert!(html.contains("<title>nureru run report: drop &lt;b&gt;&amp;&lt;/b&gt;</title>"));
    assert!(!html.contains("<b>&"));
    assert!(html.contains("l0 = 1.0e-4 # &lt;spacing&gt; &amp; more"));

    // Summary figures, angles against Young, future keys and phases.
    for row in [
        "<th>Particles</th><td>2222 fluid / 10000 wall / 30000 dummy</td>",
        "<th>Simulated time</th><td>4.000e-3 s</td>",
        "<th>Wall time per step</th><td>15.87 ms median (mean 16.10, max 31.00)</td>",
        "<th>Peak memory</th><td>25 MB</td>",
        "<th>PPE iterations per step</th><td>22.9 mean, 23 median, 24 max</td>",
        "<th>Contact angle, θ/2 method</th><td>85.2° (-4.8° from Young)</td>",
        "<th>Contact angle, fit method</th><td>83.9° (-6.1° from Young)</td>",
        "<th>Young angle</th><td>90.0°</td>",
        "<td>a_future_key</td><td class=\"n\">1.25</td>",
        "<td>neighbours</td><td class=\"n\">6.000</td><td class=\"n\">60.0</td>",
    ] {
        assert!(html.contains(row), "missing row: {row}");
    }
    assert!(
        !html.contains("volume method"),
        "no volume angle in this summary"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_run_directories_give_errors_naming_the_file() {
    let dir = tmp_dir("bad");
    let gone = dir.join("no-such-run");
    let msg = write_report(&gone).unwrap_err().to_string();
    assert!(msg.contains("no-such-run: no such run directory"), "{msg}");
    let msg = write_report(&dir).unwrap_err().to_string();
    assert!(msg.contains("summary.json"), "{msg}");

    std::fs::write(dir.join("summary.json"), "{\"steps\": 3,").unwrap();
    let msg = read_summary(&dir).unwrap_err().to_string();
    assert!(msg.contains("summary.json: not valid JSON"), "{msg}");

    std::fs::write(dir.join("summary.json"), "[1, 2]").unwrap();
    let msg = read_summary(&dir).unwrap_err().to_string();
    assert!(msg.contains("expected a JSON object"), "{msg}");

    // A summary but a garbled series.csv: the plot error comes through with the column.
    std::fs::write(dir.join("summary.json"), SUMMARY).unwrap();
    std::fs::write(dir.join("series.csv"), "step,time_s,ms_step\n0,0,?\n").unwrap();
    let msg = write_report(&dir).unwrap_err().to_string();
    assert!(msg.contains("series.csv:2: column `ms_step`"), "{msg}");

    // Nothing to plot: the page says so instead of showing empty charts.
    std::fs::write(dir.join("series.csv"), "step,time_s\n0,0\n1,1\n").unwrap();
    let html = std::fs::read_to_string(write_report(&dir).unwrap()).unwrap();
    assert!(html.contains("No plots (series.csv has no plottable columns)"));
    assert_eq!(html.matches("<img ").count(), 0);

    // A file in render/ that is not a PNG is left out with a note, never a broken image.
    std::fs::write(
        dir.join("series.csv"),
        "step,time_s,ms_step\n0,0,1\n1,1,2\n",
    )
    .unwrap();
    std::fs::create_dir_all(dir.join("render")).unwrap();
    std::fs::write(dir.join("render/side_000001.png"), "not an image").unwrap();
    let html = std::fs::read_to_string(write_report(&dir).unwrap()).unwrap();
    assert!(html.contains("side_000001.png: not a PNG file"));
    assert_eq!(html.matches("<img ").count(), 1, "only the ms/step plot");
    std::fs::remove_dir_all(&dir).ok();
}

// ---- headless Chromium -------------------------------------------------------------------

fn chromium() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    ["chromium", "chromium-browser"].iter().find_map(|name| {
        std::env::split_paths(&path)
            .map(|d| d.join(name))
            .find(|p| p.is_file())
    })
}

/// Run Chromium headless on `page` with `args`; stdout and stderr go to files (a DOM dump of
/// a page with inlined images is far larger than a pipe buffer). Killed after 60 s.
fn run_chromium(
    exe: &Path,
    work: &Path,
    tag: &str,
    args: &[String],
    page: &Path,
) -> (String, String) {
    let profile = work.join(format!("profile-{tag}"));
    std::fs::create_dir_all(&profile).unwrap();
    let (out_path, err_path) = (
        work.join(format!("{tag}.out")),
        work.join(format!("{tag}.err")),
    );
    let mut child = Command::new(exe)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--disable-background-networking",
            "--enable-logging=stderr",
            "--v=0",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(format!("file://{}", page.display()))
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out_path).unwrap())
        .stderr(std::fs::File::create(&err_path).unwrap())
        .spawn()
        .expect("start chromium");
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let err = std::fs::read_to_string(&err_path).unwrap_or_default();
            assert!(status.success(), "chromium {tag} failed ({status}):\n{err}");
            break;
        }
        if Instant::now() > deadline {
            child.kill().ok();
            child.wait().ok();
            panic!("chromium {tag} did not finish within 60 s");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    (
        std::fs::read_to_string(&out_path).unwrap_or_default(),
        std::fs::read_to_string(&err_path).unwrap_or_default(),
    )
}

/// Console messages Chromium logged (`...:CONSOLE:...] "text", source: ...`).
fn console_lines(stderr: &str) -> Vec<&str> {
    stderr.lines().filter(|l| l.contains(":CONSOLE")).collect()
}

#[test]
fn chromium_shows_the_report_without_errors() {
    let Some(exe) = chromium() else {
        println!("skipped: chromium not found (neither `chromium` nor `chromium-browser` on PATH)");
        return;
    };
    let dir = fake_run("chromium");
    let page = write_report(&dir).unwrap();
    let work = dir.join("chromium");
    std::fs::create_dir_all(&work).unwrap();

    // The console check can fail: a page that throws is caught by it.
    let bad = work.join("throws.html");
    std::fs::write(&bad, "<p>x</p><script>throw new Error('boom')</script>").unwrap();
    let (_, err) = run_chromium(&exe, &work, "control", &["--dump-dom".into()], &bad);
    assert!(
        console_lines(&err).iter().any(|l| l.contains("Uncaught")),
        "the console scan did not see a thrown error:\n{err}"
    );

    // The report: parsed DOM has the table and the images, and the console is silent.
    let (dom, err) = run_chromium(&exe, &work, "dom", &["--dump-dom".into()], &page);
    assert!(
        console_lines(&err).is_empty(),
        "console output: {:?}",
        console_lines(&err)
    );
    assert!(
        dom.contains("id=\"summary-table\""),
        "DOM has no summary table"
    );
    assert!(dom.contains("2222 fluid / 10000 wall / 30000 dummy"));
    assert_eq!(dom.matches("<img ").count(), 6);

    // The screenshot has the window's size and shows a page, not a blank.
    let shot = work.join("shot.png");
    let args = [
        format!("--screenshot={}", shot.display()),
        "--window-size=1200,1600".into(),
        "--hide-scrollbars".into(),
    ];
    run_chromium(&exe, &work, "shot", &args, &page);
    let file = std::fs::File::open(&shot).expect("no screenshot written");
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (1200, 1600));
    let ch = info.color_type.samples();
    let px: Vec<[u8; 3]> = buf[..info.buffer_size()]
        .chunks(ch)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    let distinct: std::collections::HashSet<[u8; 3]> = px.iter().copied().collect();
    let near = |p: &[u8; 3], c: [u8; 3]| p.iter().zip(c).all(|(a, b)| a.abs_diff(b) < 40);
    let white_ish = px.iter().filter(|p| p.iter().all(|&c| c >= 240)).count();
    let dark = px.iter().filter(|p| p.iter().all(|&c| c < 100)).count();
    // Below the header (whose rule is the same blue), blue comes only from the plot lines.
    let plot_blue = px[300 * 1200..]
        .iter()
        .filter(|p| near(p, [31, 119, 180]))
        .count();
    let badge_green = px.iter().filter(|p| near(p, [44, 160, 44])).count();
    println!(
        "screenshot: {} colours, {white_ish} white-ish, {dark} dark, {plot_blue} plot blue, {badge_green} badge green",
        distinct.len()
    );
    assert!(distinct.len() > 200, "only {} colours", distinct.len());
    assert!(white_ish < px.len() * 97 / 100, "page is nearly blank");
    assert!(dark > 5_000, "little text visible: {dark} dark pixels");
    assert!(
        plot_blue > 1_000,
        "plot images not visible: {plot_blue} blue pixels"
    );
    assert!(
        badge_green > 300,
        "status badge not visible: {badge_green} pixels"
    );
    // NURERU_KEEP_REPORT=1 keeps the directory (report, DOM dump, screenshot) to look at.
    if std::env::var_os("NURERU_KEEP_REPORT").is_none() {
        std::fs::remove_dir_all(&dir).ok();
    } else {
        println!("kept {}", dir.display());
    }
}
