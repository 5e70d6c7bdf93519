//! The generic chart: named line or marker series, axis labels, an optional title in a
//! fixed band at the top, a legend, an optional y = x reference line, linear or log y.

use super::{PlotError, ensure_font, fmt_num, fmt_tick};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use std::ops::Range;
use std::path::Path;

/// Series colours, in order (RGB). Series `i` uses `PALETTE[i % PALETTE.len()]`.
pub const PALETTE: [(u8, u8, u8); 6] = [
    (31, 119, 180),
    (214, 39, 40),
    (44, 160, 44),
    (255, 127, 14),
    (148, 103, 189),
    (140, 86, 75),
];

/// Height of the band at the top that holds the title; it stays blank without a title, so
/// titled and untitled plots of one size have the same chart area.
pub const TITLE_BAND_PX: u32 = 44;

const REFERENCE: RGBColor = RGBColor(120, 120, 120);
const INK: RGBColor = RGBColor(40, 40, 40);

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesKind {
    /// A polyline; a non-finite point breaks it into separate pieces.
    Line,
    /// One filled circle per finite point.
    Points,
    /// A dashed polyline (reference values such as the Young angle).
    Dashed,
}

/// One named data series.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// `(x, y)` points; non-finite ones are skipped (lines break there).
    pub points: Vec<(f64, f64)>,
    /// How to draw it.
    pub kind: SeriesKind,
}

impl Series {
    /// A line series.
    pub fn line(name: &str, points: Vec<(f64, f64)>) -> Self {
        Self {
            name: name.into(),
            points,
            kind: SeriesKind::Line,
        }
    }
    /// A marker series.
    pub fn points(name: &str, points: Vec<(f64, f64)>) -> Self {
        Self {
            name: name.into(),
            points,
            kind: SeriesKind::Points,
        }
    }
}

/// A chart to draw with [`line_plot`].
#[derive(Debug, Clone)]
pub struct LinePlot {
    /// Title (drawn in the top band), or none.
    pub title: Option<String>,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// The series, drawn in order with [`PALETTE`] colours.
    pub series: Vec<Series>,
    /// Logarithmic y axis (non-positive values are left out).
    pub log_y: bool,
    /// Draw the y = x line (grey, in the legend as "y = x").
    pub identity_line: bool,
    /// Fixed x range; default: the data's.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; default: the data's, padded 5 %.
    pub y_range: Option<(f64, f64)>,
    /// Image size in pixels (width, height).
    pub size: (u32, u32),
}

impl Default for LinePlot {
    fn default() -> Self {
        Self {
            title: None,
            x_label: String::new(),
            y_label: String::new(),
            series: Vec::new(),
            log_y: false,
            identity_line: false,
            x_range: None,
            y_range: None,
            size: super::PLOT_SIZE,
        }
    }
}

fn colour(i: usize) -> RGBColor {
    let (r, g, b) = PALETTE[i % PALETTE.len()];
    RGBColor(r, g, b)
}

/// Draw `plot` into the PNG file `path`.
pub fn line_plot(plot: &LinePlot, path: &Path) -> Result<(), PlotError> {
    ensure_font();
    let (w, h) = plot.size;
    if w < 200 || h < 150 + TITLE_BAND_PX {
        return Err(PlotError::NoData {
            path: path.to_path_buf(),
            message: format!(
                "image size {w}x{h} is too small (at least 200x{})",
                150 + TITLE_BAND_PX
            ),
        });
    }
    let usable = |&(x, y): &(f64, f64)| x.is_finite() && y.is_finite() && (!plot.log_y || y > 0.0);
    let all: Vec<(f64, f64)> = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(usable)
        .collect();
    let x_range = match plot.x_range {
        Some(r) => checked(r, "x", path)?,
        None => padded(extent(all.iter().map(|p| p.0)), 0.0, path, "x")?,
    };
    let y_range = match plot.y_range {
        Some(r) => checked(r, "y", path)?,
        None if plot.log_y => {
            let (lo, hi) = extent(all.iter().map(|p| p.1)).ok_or_else(|| no_data(path))?;
            (lo / 1.5)..(hi * 1.5)
        }
        None => padded(extent(all.iter().map(|p| p.1)), 0.05, path, "y")?,
    };
    if plot.log_y && y_range.start <= 0.0 {
        return Err(PlotError::NoData {
            path: path.to_path_buf(),
            message: "a log y axis needs a positive range".into(),
        });
    }
    let draw_err = |e: &dyn std::fmt::Display| PlotError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let root = BitMapBackend::new(path, (w, h)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| draw_err(&e))?;
    let (band, body) = root.split_vertically(TITLE_BAND_PX);
    if let Some(title) = plot.title.as_deref().filter(|t| !t.is_empty()) {
        let style =
            ("sans-serif", 26)
                .into_font()
                .color(&INK)
                .pos(plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Center,
                    plotters::style::text_anchor::VPos::Center,
                ));
        band.draw_text(title, &style, (w as i32 / 2, TITLE_BAND_PX as i32 / 2 + 4))
            .map_err(|e| draw_err(&e))?;
    }
    let y_span = y_range.end - y_range.start;
    if plot.log_y {
        draw_body(&body, plot, x_range, y_range.log_scale(), y_span, &usable)
    } else {
        draw_body(&body, plot, x_range, y_range, y_span, &usable)
    }
    .map_err(|e| draw_err(&e))?;
    root.present().map_err(|e| draw_err(&e))
}

fn draw_body<Y>(
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    plot: &LinePlot,
    x_range: Range<f64>,
    y_coord: Y,
    y_span: f64,
    usable: &dyn Fn(&(f64, f64)) -> bool,
) -> Result<(), String>
where
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    // Tick spacing is about a tenth of the range (plotters picks ~10 labels per axis).
    let x_step = (x_range.end - x_range.start) / 10.0;
    let y_step = y_span / 10.0;
    let mut chart = ChartBuilder::on(area)
        .margin_left(12)
        .margin_right(28)
        .margin_bottom(10)
        .x_label_area_size(56)
        .y_label_area_size(84)
        .build_cartesian_2d(x_range.clone(), y_coord)
        .map_err(msg)?;
    let label_font = ("sans-serif", 16).into_font().color(&INK);
    let desc_font = ("sans-serif", 19).into_font().color(&INK);
    chart
        .configure_mesh()
        .x_desc(plot.x_label.as_str())
        .y_desc(plot.y_label.as_str())
        .label_style(label_font.clone())
        .axis_desc_style(desc_font)
        .x_label_formatter(&|v| fmt_tick(*v, x_step))
        .y_label_formatter(&|v| {
            if plot.log_y {
                fmt_num(*v)
            } else {
                fmt_tick(*v, y_step)
            }
        })
        .light_line_style(RGBColor(236, 236, 236))
        .bold_line_style(RGBColor(214, 214, 214))
        .axis_style(INK)
        .draw()
        .map_err(msg)?;
    if plot.identity_line {
        let (a, b) = (x_range.start, x_range.end);
        chart
            .draw_series(DashedLineSeries::new(
                vec![(a, a), (b, b)],
                8,
                5,
                REFERENCE.stroke_width(2),
            ))
            .map_err(msg)?
            .label("y = x")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], REFERENCE.stroke_width(2))
            });
    }
    for (i, s) in plot.series.iter().enumerate() {
        let c = colour(i);
        let finite: Vec<(f64, f64)> = s.points.iter().copied().filter(usable).collect();
        if finite.is_empty() {
            continue;
        }
        let anno = match s.kind {
            SeriesKind::Points => chart
                .draw_series(finite.iter().map(|&p| Circle::new(p, 5, c.filled())))
                .map_err(msg)?,
            SeriesKind::Dashed => chart
                .draw_series(DashedLineSeries::new(finite, 10, 6, c.stroke_width(2)))
                .map_err(msg)?,
            SeriesKind::Line => {
                let mut pieces = pieces(&s.points, usable).into_iter();
                let first = pieces.next().unwrap_or_default();
                for rest in pieces.chain(std::iter::once(first.clone())) {
                    // A lone point between gaps would be invisible as a line.
                    if let [p] = rest[..] {
                        chart
                            .draw_series(std::iter::once(Circle::new(p, 3, c.filled())))
                            .map_err(msg)?;
                    }
                    chart
                        .draw_series(LineSeries::new(rest, c.stroke_width(2)))
                        .map_err(msg)?;
                }
                // The legend entry hangs on an empty series.
                chart
                    .draw_series(LineSeries::new(Vec::new(), c.stroke_width(2)))
                    .map_err(msg)?
            }
        };
        anno.label(s.name.as_str())
            .legend(move |(x, y)| match s.kind {
                SeriesKind::Points => Circle::new((x + 11, y), 5, c.filled()).into_dyn(),
                _ => PathElement::new(vec![(x, y), (x + 22, y)], c.stroke_width(2)).into_dyn(),
            });
    }
    let drawn = plot.series.iter().filter(|s| s.points.iter().any(usable));
    let entries = drawn.count() + usize::from(plot.identity_line);
    // One series is named by the title and axis label already.
    if entries >= 2 {
        chart
            .configure_series_labels()
            .label_font(label_font)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(190, 190, 190))
            .position(legend_corner(plot, &x_range, usable))
            .draw()
            .map_err(msg)?;
    }
    Ok(())
}

/// The chart corner with the fewest data points near it, for the legend (upper right on ties).
fn legend_corner(
    plot: &LinePlot,
    x: &Range<f64>,
    usable: &dyn Fn(&(f64, f64)) -> bool,
) -> SeriesLabelPosition {
    let ys: Vec<f64> = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().filter(|p| usable(p)).map(|p| p.1))
        .map(|y| if plot.log_y { y.log10() } else { y })
        .collect();
    let (y0, y1) = match plot.y_range {
        Some((a, b)) if plot.log_y => (a.log10(), b.log10()),
        Some(r) => r,
        None => extent(ys.iter().copied()).unwrap_or((0.0, 1.0)),
    };
    let (sx, sy) = ((x.end - x.start).max(1e-300), (y1 - y0).max(1e-300));
    let mut counts = [0usize; 4]; // UR, UL, LR, LL
    for s in &plot.series {
        for p in s.points.iter().filter(|p| usable(p)) {
            let y = if plot.log_y { p.1.log10() } else { p.1 };
            let (u, v) = ((p.0 - x.start) / sx, (y - y0) / sy);
            let (right, left, top, bottom) = (u > 0.6, u < 0.4, v > 0.7, v < 0.3);
            for (i, hit) in [right && top, left && top, right && bottom, left && bottom]
                .into_iter()
                .enumerate()
            {
                counts[i] += usize::from(hit);
            }
        }
    }
    let best = (0..4).min_by_key(|&i| counts[i]).unwrap_or(0);
    [
        SeriesLabelPosition::UpperRight,
        SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::LowerRight,
        SeriesLabelPosition::LowerLeft,
    ][best]
        .clone()
}

/// Contiguous runs of usable points (a line breaks at unusable ones); single points kept.
fn pieces(points: &[(f64, f64)], usable: &dyn Fn(&(f64, f64)) -> bool) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut cur = Vec::new();
    for p in points {
        if usable(p) {
            cur.push(*p);
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn msg<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

fn extent(v: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    v.fold(None, |acc, x| match acc {
        None => Some((x, x)),
        Some((lo, hi)) => Some((lo.min(x), hi.max(x))),
    })
}

fn no_data(path: &Path) -> PlotError {
    PlotError::NoData {
        path: path.to_path_buf(),
        message: "no finite data points to plot".into(),
    }
}

fn padded(
    e: Option<(f64, f64)>,
    frac: f64,
    path: &Path,
    _axis: &str,
) -> Result<Range<f64>, PlotError> {
    let (lo, hi) = e.ok_or_else(|| no_data(path))?;
    if hi > lo {
        let pad = (hi - lo) * frac;
        return Ok((lo - pad)..(hi + pad));
    }
    let pad = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
    Ok((lo - pad)..(hi + pad))
}

fn checked((lo, hi): (f64, f64), axis: &str, path: &Path) -> Result<Range<f64>, PlotError> {
    if lo.is_finite() && hi.is_finite() && hi > lo {
        Ok(lo..hi)
    } else {
        Err(PlotError::NoData {
            path: path.to_path_buf(),
            message: format!("bad {axis} range {lo}..{hi}"),
        })
    }
}
