//! Progress display: an indicatif bar on a terminal, plain lines otherwise.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Progress of a stepping loop.
pub struct Progress {
    bar: Option<ProgressBar>,
    total: u64,
    start: Instant,
    last_line: Instant,
    quiet: bool,
}

impl Progress {
    /// A progress display for `total` steps; `quiet` prints nothing.
    pub fn new(total: u64, label: &str, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let b = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
            b.set_style(
                ProgressStyle::with_template(
                    "{prefix} [{bar:30}] {pos}/{len} steps  {msg}  eta {eta}",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            b.set_prefix(label.to_string());
            b
        });
        Self {
            bar,
            total,
            start: Instant::now(),
            last_line: Instant::now(),
            quiet,
        }
    }

    /// Report step `done` at simulated time `t`.
    pub fn update(&mut self, done: u64, t: f64) {
        let el = self.start.elapsed().as_secs_f64();
        let rate = if el > 0.0 { done as f64 / el } else { 0.0 };
        let msg = format!("t = {t:.4e} s  {rate:.1} steps/s");
        if let Some(b) = &self.bar {
            b.set_position(done);
            b.set_message(msg);
        } else if !self.quiet
            && (self.last_line.elapsed() > Duration::from_secs(10) || done == self.total)
        {
            self.last_line = Instant::now();
            let eta = if rate > 0.0 {
                (self.total - done.min(self.total)) as f64 / rate
            } else {
                0.0
            };
            eprintln!("step {done}/{} {msg} eta {eta:.0} s", self.total);
        }
    }

    /// Remove the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
