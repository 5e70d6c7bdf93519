//! Plot output: files and sizes, text drawn with the bundled font, colours of the series,
//! and clear errors for bad series.csv files.

use nureru::plot::{
    LinePlot, PALETTE, PlotError, Series, SweepPoint, TITLE_BAND_PX, line_plot, plot_run,
    sweep_plot,
};
use std::path::{Path, PathBuf};

/// A decoded RGB image.
struct Img {
    w: usize,
    h: usize,
    rgb: Vec<[u8; 3]>,
}

impl Img {
    fn read(path: &Path) -> Img {
        let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut reader = png::Decoder::new(file).read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        let ch = match info.color_type {
            png::ColorType::Rgb => 3,
            png::ColorType::Rgba => 4,
            other => panic!("unexpected colour type {other:?}"),
        };
        let rgb = buf[..info.buffer_size()]
            .chunks(ch)
            .map(|p| [p[0], p[1], p[2]])
            .collect();
        Img {
            w: info.width as usize,
            h: info.height as usize,
            rgb,
        }
    }
    fn at(&self, x: usize, y: usize) -> [u8; 3] {
        self.rgb[y * self.w + x]
    }
    /// Pixels in `[x0, x1) × [y0, y1)` satisfying `f`.
    fn count(
        &self,
        (x0, x1): (usize, usize),
        (y0, y1): (usize, usize),
        f: impl Fn([u8; 3]) -> bool,
    ) -> usize {
        let mut n = 0;
        for y in y0..y1.min(self.h) {
            for x in x0..x1.min(self.w) {
                n += usize::from(f(self.at(x, y)));
            }
        }
        n
    }
    fn count_colour(&self, c: (u8, u8, u8)) -> usize {
        self.count((0, self.w), (0, self.h), |p| p == [c.0, c.1, c.2])
    }
}

fn dark(p: [u8; 3]) -> bool {
    p.iter().all(|&c| c < 120)
}

fn tmp_dir(tag: &str) -> PathBuf {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_nanos();
    let d = std::env::temp_dir().join(format!("nureru-plot-{tag}-{}-{nanos}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// 41 rows: kinetic energy decaying over four decades from zero at rest, a contact angle
/// that is unmeasurable (empty / NaN) for the first rows.
fn fake_series() -> String {
    let mut s = String::from(
        "step,time_s,kinetic_energy_j,ppe_iterations,ppe_residual,ms_step,contact_angle_half_deg\n",
    );
    for i in 0..=40 {
        let t = i as f64 * 1e-3;
        let ke = if i == 0 {
            0.0
        } else {
            1e-4 * (-(i as f64) / 4.0).exp()
        };
        let angle = match i {
            0..=2 => String::new(),
            3 => "NaN".into(),
            _ => format!("{}", 90.0 + 30.0 * (-(i as f64) / 10.0).exp()),
        };
        s += &format!(
            "{i},{t},{ke},{},{},{},{angle}\n",
            20 + i % 7,
            1e-9,
            3.0 + 0.1 * i as f64
        );
    }
    s
}

#[test]
fn plot_run_writes_the_present_columns_at_900x600() {
    let dir = tmp_dir("run");
    std::fs::write(dir.join("series.csv"), fake_series()).unwrap();
    std::fs::write(dir.join("summary.json"), r#"{"young_angle_deg": 95.0}"#).unwrap();
    let written = plot_run(&dir).unwrap();
    let names: Vec<String> = written
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    // max_speed_m_s is not in the file, so there is no max-speed plot.
    assert_eq!(
        names,
        [
            "contact_angle.png",
            "kinetic_energy.png",
            "ppe_iterations.png",
            "ms_per_step.png"
        ]
    );
    for p in &written {
        assert_eq!(p.parent().unwrap(), dir.join("plots"));
        let img = Img::read(p);
        assert_eq!((img.w, img.h), (900, 600), "{}", p.display());
    }
    // The contact-angle plot has the measured line (first colour) and the dashed Young line
    // (second colour); each covers a good stretch of the 900 px width.
    let angle = Img::read(&written[0]);
    assert!(
        angle.count_colour(PALETTE[0]) > 500,
        "measured line missing"
    );
    assert!(angle.count_colour(PALETTE[1]) > 300, "Young line missing");
    assert_eq!(
        angle.count_colour(PALETTE[2]),
        0,
        "only two series expected"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// With a `surface_work_j` column the run gets an energy-budget plot: kinetic energy,
/// cumulative work, and the bound of `summary.json` as a third (dashed) series.
#[test]
fn energy_budget_plot_has_energy_work_and_bound() {
    let dir = tmp_dir("energy");
    let mut csv = String::from("step,time_s,kinetic_energy_j,surface_work_j\n");
    for i in 0..=40 {
        let t = i as f64 * 1e-3;
        csv += &format!(
            "{i},{t},{},{}\n",
            1e-8 * (1.0 + (i % 5) as f64),
            2e-8 * i as f64
        );
    }
    std::fs::write(dir.join("series.csv"), csv).unwrap();
    let summary = r#"{"energy_budget": {"release_bound_j": 3.0e-7}}"#;
    std::fs::write(dir.join("summary.json"), summary).unwrap();
    let written = plot_run(&dir).unwrap();
    let energy = written
        .iter()
        .find(|p| p.ends_with("energy_budget.png"))
        .expect("energy-budget plot");
    let img = Img::read(energy);
    for (k, what) in ["kinetic energy", "work", "bound"].iter().enumerate() {
        assert!(img.count_colour(PALETTE[k]) > 300, "{what} line missing");
    }
    std::fs::remove_dir_all(&dir).ok();
}

fn titled(title: Option<&str>, path: &Path) {
    let plot = LinePlot {
        title: title.map(str::to_string),
        x_label: "time [s]".into(),
        y_label: "energy [J]".into(),
        series: vec![Series::line("a", vec![(0.0, 1.0), (1.0, 2.0), (2.0, 1.5)])],
        ..LinePlot::default()
    };
    line_plot(&plot, path).unwrap();
}

#[test]
fn text_renders_with_the_bundled_font() {
    let dir = tmp_dir("font");
    let (with, without) = (dir.join("with.png"), dir.join("without.png"));
    titled(Some("Kinetic energy of the droplet"), &with);
    titled(None, &without);
    let band = TITLE_BAND_PX as usize;
    let a = Img::read(&with);
    let b = Img::read(&without);
    assert_eq!((a.w, a.h), (900, 600));
    let dark_in_band = |img: &Img| img.count((0, img.w), (0, band), dark);
    let not_white = |img: &Img| img.count((0, img.w), (0, band), |p| p != [255, 255, 255]);
    // A 26 px title of 29 characters darkens well over a thousand pixels, all near the middle.
    assert!(
        dark_in_band(&a) > 1000,
        "title pixels: {}",
        dark_in_band(&a)
    );
    assert_eq!(
        a.count((0, 250), (0, band), |p| p != [255, 255, 255]),
        0,
        "title should be centred"
    );
    assert_eq!(
        not_white(&b),
        0,
        "the title band must be blank without a title"
    );
    // Axis text (y tick labels and the rotated y label) left of the axis: only glyphs are
    // drawn there, so dark pixels prove the font works for every label, titled or not.
    for img in [&a, &b] {
        let labels = img.count((0, 70), (band + 20, img.h - 80), dark);
        assert!(labels > 150, "axis label pixels: {labels}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sweep_plot_has_one_marker_colour_per_model_and_the_identity_line() {
    let dir = tmp_dir("sweep");
    let path = dir.join("nested/sweep.png");
    let mut pts = Vec::new();
    for (k, young) in [30.0, 60.0, 90.0, 120.0, 150.0].iter().enumerate() {
        pts.push(SweepPoint {
            model: "natsume".into(),
            young_deg: *young,
            measured_deg: young + 5.0,
        });
        pts.push(SweepPoint {
            model: "kondo".into(),
            young_deg: *young,
            measured_deg: young - 8.0 + k as f64,
        });
    }
    pts.push(SweepPoint {
        model: "kondo".into(),
        young_deg: 170.0,
        measured_deg: f64::NAN,
    });
    sweep_plot(&pts, None, &path).unwrap();
    let img = Img::read(&path);
    assert_eq!((img.w, img.h), (800, 800));
    // Five filled r = 5 circles (~80 px each) plus a legend marker per model.
    for (i, model) in ["natsume", "kondo"].iter().enumerate() {
        let n = img.count_colour(PALETTE[i]);
        assert!((300..1000).contains(&n), "{model}: {n} marker pixels");
    }
    assert_eq!(img.count_colour(PALETTE[2]), 0, "two models, two colours");
    // The grey y = x line is dashed across the diagonal of a ~650 px square chart.
    let grey = img.count_colour((120, 120, 120));
    assert!(grey > 800, "identity line pixels: {grey}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn log_axis_and_gaps_render() {
    let dir = tmp_dir("log");
    let path = dir.join("log.png");
    let mut pts: Vec<(f64, f64)> = (0..30)
        .map(|i| (i as f64, 10f64.powf(-(i as f64) / 5.0)))
        .collect();
    pts[10].1 = f64::NAN;
    pts[0].1 = 0.0; // left out on a log axis
    let plot = LinePlot {
        series: vec![Series::line("decay", pts)],
        log_y: true,
        ..LinePlot::default()
    };
    line_plot(&plot, &path).unwrap();
    assert!(Img::read(&path).count_colour(PALETTE[0]) > 400);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_series_files_give_errors_naming_the_problem() {
    let dir = tmp_dir("bad");
    let csv = dir.join("series.csv");

    std::fs::write(&csv, "step,kinetic_energy_j\n0,1\n").unwrap();
    let e = plot_run(&dir).unwrap_err();
    assert!(matches!(&e, PlotError::MissingColumn { column, .. } if column == "time_s"));
    let msg = e.to_string();
    assert!(
        msg.contains("series.csv") && msg.contains("`time_s`"),
        "{msg}"
    );

    std::fs::write(&csv, "step,time_s,ms_step\n0,0,1.5\n1,0.1,fast\n").unwrap();
    let msg = plot_run(&dir).unwrap_err().to_string();
    assert!(
        msg.contains("series.csv:3: column `ms_step`: `fast` is not a number"),
        "{msg}"
    );

    std::fs::write(&csv, "step,time_s,ms_step\n0,0\n").unwrap();
    let msg = plot_run(&dir).unwrap_err().to_string();
    assert!(
        msg.contains("series.csv:2: 2 fields, but the header has 3"),
        "{msg}"
    );

    std::fs::remove_file(&csv).unwrap();
    let msg = plot_run(&dir).unwrap_err().to_string();
    assert!(msg.contains("series.csv"), "{msg}");

    // A chart with nothing finite is an error, not a panic or an empty picture.
    let plot = LinePlot {
        series: vec![Series::line("nan", vec![(0.0, f64::NAN), (f64::NAN, 1.0)])],
        ..LinePlot::default()
    };
    let msg = line_plot(&plot, &dir.join("x.png"))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("no finite data"), "{msg}");
    std::fs::remove_dir_all(&dir).ok();
}
