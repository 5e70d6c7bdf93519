//! PNG plots (plotters, pure-Rust bitmap backend): a generic line/marker chart, the plots
//! of a run's `series.csv` ([`plot_run`]) and the contact-angle sweep chart ([`sweep_plot`]).
//!
//! Text is drawn with the DejaVu Sans font compiled into the binary (`assets/`), so plots
//! have titles, tick labels and legends on machines without any font package.

mod chart;
mod run;
mod table;

pub use chart::{LinePlot, PALETTE, Series, SeriesKind, TITLE_BAND_PX, line_plot};
pub(crate) use run::json_number;
pub use run::{PLOT_SIZE, SweepPoint, check_run_dir, plot_run, sweep_plot};
pub use table::SeriesTable;

use std::path::PathBuf;

/// Why a plot could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// Reading or creating a file or directory failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The CSV file has no header line.
    #[error("{}: empty file (expected a header line of column names)", path.display())]
    Empty {
        /// The CSV file.
        path: PathBuf,
    },
    /// A column the plot needs is not in the header.
    #[error("{}: missing column `{column}` (header has: {header})", path.display())]
    MissingColumn {
        /// The CSV file.
        path: PathBuf,
        /// The column name.
        column: String,
        /// The header's column names, comma-separated.
        header: String,
    },
    /// The header names a column twice, or has an empty name.
    #[error("{}: header: {message}", path.display())]
    BadHeader {
        /// The CSV file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A row has a different number of fields than the header.
    #[error("{}:{line}: {found} fields, but the header has {expected} columns", path.display())]
    BadRow {
        /// The CSV file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// Number of header columns.
        expected: usize,
        /// Number of fields on the line.
        found: usize,
    },
    /// A field is not a number (empty fields and `NaN` are accepted as "not measured").
    #[error("{}:{line}: column `{column}`: `{value}` is not a number", path.display())]
    BadValue {
        /// The CSV file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// The column name.
        column: String,
        /// The offending text.
        value: String,
    },
    /// The chart has nothing finite to show, or bad ranges.
    #[error("{}: {message}", path.display())]
    NoData {
        /// The PNG that was to be written.
        path: PathBuf,
        /// What is missing.
        message: String,
    },
    /// The drawing backend failed (typically writing the PNG).
    #[error("{}: drawing failed: {message}", path.display())]
    Draw {
        /// The PNG that was to be written.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
}

/// Register the bundled font as plotters' "sans-serif" family (once per process).
pub fn ensure_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
        // The bytes are a valid TrueType font checked in with the source; a failure here
        // would only mean text is missing, which the plot tests detect.
        let _ =
            plotters::style::register_font("sans-serif", plotters::style::FontStyle::Normal, FONT);
    });
}

/// Compact tick-label text for a number: plain for moderate magnitudes, `1.5e-4` otherwise.
pub fn fmt_num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.1e}");
        // "1.0e-4" -> "1e-4"
        return s.replace(".0e", "e");
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// Tick-label text for a value on a linear axis whose ticks are about `step` apart: enough
/// digits to tell neighbouring ticks apart, trailing zeros dropped.
pub fn fmt_tick(v: f64, step: f64) -> String {
    if !(step.is_finite() && step > 0.0) || v == 0.0 || !v.is_finite() {
        return fmt_num(v);
    }
    let step_exp = step.log10().floor() as i32;
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let digits = (a.log10().floor() as i32 - step_exp).clamp(0, 6) as usize;
        let s = format!("{v:.digits$e}");
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        return format!("{mantissa}e{exp}");
    }
    let decimals = (-step_exp).clamp(0, 10) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::{fmt_num, fmt_tick};

    #[test]
    fn ticks_keep_enough_digits_for_their_spacing() {
        assert_eq!(fmt_tick(0.00098, 0.00001), "9.8e-4");
        assert_eq!(fmt_tick(0.00101, 0.00001), "0.00101");
        assert_eq!(fmt_tick(0.0105, 0.0005), "0.0105");
        assert_eq!(fmt_tick(0.01, 0.002), "0.01");
        assert_eq!(fmt_tick(120.0, 20.0), "120");
        assert_eq!(fmt_tick(3.5e-9, 5e-10), "3.5e-9");
        assert_eq!(fmt_tick(0.0, 5e-10), "0");
        assert_eq!(fmt_tick(22.4, 0.2), "22.4");
    }

    #[test]
    fn tick_labels_are_compact() {
        assert_eq!(fmt_num(0.0), "0");
        assert_eq!(fmt_num(0.25), "0.25");
        assert_eq!(fmt_num(120.0), "120");
        assert_eq!(fmt_num(1.0e-4), "1e-4");
        assert_eq!(fmt_num(2.5e-6), "2.5e-6");
        assert_eq!(fmt_num(-0.002), "-0.002");
    }
}
