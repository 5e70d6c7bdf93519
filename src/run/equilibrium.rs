//! Equilibrium detection of a settling drop and the window means reported at the end.
//!
//! Particle drops never come fully to rest (spurious surface currents,
//! docs/known-problems.md), so "settled" is judged on window means: over two consecutive
//! windows of `[measure] equilibrium_window` seconds, the mean θ/2 angle changes by at most
//! `equilibrium_angle_tol` degrees and the mean kinetic energy by at most
//! `equilibrium_energy_tol` (relative), after `equilibrium_min_time`.

use crate::measure::ContactAngles;
use crate::scenario::MeasureSpec;

/// One measurement.
#[derive(Debug, Clone, Copy)]
struct Sample {
    time: f64,
    energy: f64,
    angles: ContactAngles,
}

/// Recorded samples of a run.
#[derive(Debug, Default)]
pub struct Monitor {
    samples: Vec<Sample>,
}

fn mean(v: impl Iterator<Item = f64>) -> Option<f64> {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    (n > 0).then(|| s / n as f64)
}

impl Monitor {
    /// Record a measurement at `time`.
    pub fn push(&mut self, time: f64, energy: f64, angles: ContactAngles) {
        self.samples.push(Sample {
            time,
            energy,
            angles,
        });
    }

    fn window(&self, from: f64, to: f64) -> impl Iterator<Item = &Sample> {
        self.samples
            .iter()
            .filter(move |s| s.time > from && s.time <= to)
    }

    /// Window means (energy, θ/2) over (from, to]; `None` unless the drop had a θ/2 angle
    /// (was on the plate) at every sample of the window.
    fn means(&self, from: f64, to: f64) -> Option<(f64, f64)> {
        if self.window(from, to).any(|s| s.angles.half.is_none()) {
            return None;
        }
        let e = mean(self.window(from, to).map(|s| s.energy))?;
        let a = mean(self.window(from, to).filter_map(|s| s.angles.half))?;
        Some((e, a))
    }

    /// Whether the drop has settled by the criteria of `spec` at time `now`.
    pub fn settled(&self, spec: &MeasureSpec, now: f64) -> bool {
        let w = spec.equilibrium_window;
        if now < spec.equilibrium_min_time.max(2.0 * w) {
            return false;
        }
        let (Some((e1, a1)), Some((e2, a2))) =
            (self.means(now - 2.0 * w, now - w), self.means(now - w, now))
        else {
            return false;
        };
        (a2 - a1).abs() <= spec.equilibrium_angle_tol
            && (e2 - e1).abs() <= spec.equilibrium_energy_tol * e1.max(e2)
    }

    /// Whether the last sample had a θ/2 angle (the drop touched the plate); `None` before
    /// any sample.
    pub fn last_on_plate(&self) -> Option<bool> {
        self.samples.last().map(|s| s.angles.half.is_some())
    }

    /// Mean of each angle over the last `window` seconds (the reported final angles).
    pub fn final_angles(&self, window: f64) -> ContactAngles {
        let Some(last) = self.samples.last() else {
            return ContactAngles::default();
        };
        let from = last.time - window;
        let m = |f: fn(&ContactAngles) -> Option<f64>| {
            mean(self.window(from, last.time).filter_map(|s| f(&s.angles)))
        };
        ContactAngles {
            half: m(|a| a.half),
            fit: m(|a| a.fit),
            volume: m(|a| a.volume),
        }
    }
}
