//! The oscillating free drop (`nureru oscillate`): the dynamic check of the calibrated
//! surface tension. [`crate::calibrate`] makes the *pressure* inside a round drop 2γ_l/R; a
//! drop released as a spheroid must also *oscillate* at the frequency its surface tension
//! gives, which tests the restoring force of the shape, not only its mean.
//!
//! References (linear theory, small amplitude):
//! - Lord Rayleigh, "On the capillary phenomena of jets", Proc. R. Soc. Lond. 29:71–97 (1879):
//!   an inviscid drop's mode l oscillates at ω_l² = l (l − 1)(l + 2) γ / (ρ R³), so the
//!   l = 2 (spheroidal) mode has ω² = 8 γ / (ρ R³) ([`rayleigh_period`]).
//! - H. Lamb, *Hydrodynamics*, 6th ed. (1932), §355: a slightly viscous drop's mode l decays as
//!   exp(−(l − 1)(2l + 1) ν t / R²), i.e. at 5 ν / R² for l = 2 ([`lamb_decay_rate`]).
//!
//! The drop is a lattice spheroid of the volume of a sphere of radius R, axes
//! a = R q^(−1/3) (x, y) and c = R q^(2/3) (z) for an aspect ratio q = c/a, without gravity or
//! walls. Its deformation is measured by the second moments of the liquid about its centre,
//! D = (⟨z²⟩ − (⟨x²⟩ + ⟨y²⟩)/2) / R² (the spheroid has D = (c² − a²) / (5 R²)), whose turning
//! points give the period and whose swings give the decay rate.

use crate::calibrate::FreeDropError;
use crate::particles::Vec3;
use crate::scenario::{Scenario, ScenarioError};
use crate::step::Simulation;
use std::f64::consts::PI;

/// Period [s] of the l = 2 mode of an inviscid drop (Rayleigh 1879): 2π / √(8γ / (ρ R³)).
pub fn rayleigh_period(gamma: f64, density: f64, radius: f64) -> f64 {
    2.0 * PI / (8.0 * gamma / (density * radius.powi(3))).sqrt()
}

/// Amplitude decay rate [1/s] of the l = 2 mode of a slightly viscous drop (Lamb 1932,
/// §355): 5 ν / R² with ν = μ / ρ.
pub fn lamb_decay_rate(viscosity: f64, density: f64, radius: f64) -> f64 {
    5.0 * viscosity / density / (radius * radius)
}

/// Semi-axes (a, a, c) [m] of the spheroid of aspect ratio `aspect` = c/a with the volume of
/// a sphere of radius `radius`.
pub fn spheroid_axes(radius: f64, aspect: f64) -> [f64; 3] {
    let a = radius * aspect.powf(-1.0 / 3.0);
    [a, a, radius * aspect.powf(2.0 / 3.0)]
}

/// The reference oscillating drop: a water spheroid of volume-equivalent radius `radius_l0`
/// l0 and aspect ratio `aspect` under the `natsume` model (the free drop of
/// [`crate::calibrate::reference_scenario`], same numerics), `overrides` in `--set` syntax.
pub fn spheroid_scenario(
    radius_l0: f64,
    aspect: f64,
    steps: u64,
    overrides: &[String],
) -> Result<Scenario, ScenarioError> {
    let l0 = 1.0e-4;
    let [a, b, c] = spheroid_axes(radius_l0 * l0, aspect);
    let text = format!(
        "name = \"oscillating-drop\"\n\
         description = \"free water spheroid, c/a = {aspect}, volume of a sphere of {radius_l0} l0\"\n\
         [numerics]\nl0 = {l0:e}\ndt = 1.0e-5\nsteps = {steps}\ngravity = [0.0, 0.0, 0.0]\n\
         [fluid]\nmaterial = \"water\"\n[wetting]\nmodel = \"natsume\"\nyoung_angle_deg = 90.0\n\
         [[geometry]]\ntype = \"ellipsoid\"\ncenter = [0.0, 0.0, 0.0]\n\
         semi_axes = [{a:e}, {b:e}, {c:e}]\n[domain]\nmargin = 20.0\n"
    );
    Scenario::from_toml_with_overrides(&text, "oscillating-drop.toml", overrides)
}

/// One turning point of the deformation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurningPoint {
    /// Time [s].
    pub time: f64,
    /// Deformation D there.
    pub deformation: f64,
}

/// What an oscillating drop shows.
#[derive(Debug, Clone)]
pub struct Oscillation {
    /// Liquid particles at the start.
    pub particles: usize,
    /// Volume-equivalent radius R = (3 N / 4π)^(1/3) l0 [m].
    pub radius: f64,
    /// Rayleigh's l = 2 period for R and the liquid's γ_l and ρ [s].
    pub rayleigh_period: f64,
    /// Lamb's l = 2 decay rate for R and the liquid's ν [1/s].
    pub lamb_decay_rate: f64,
    /// (time [s], D) at every step, the start included.
    pub series: Vec<(f64, f64)>,
    /// Turning points of D after the start (the start itself is one, not listed).
    pub turning_points: Vec<TurningPoint>,
}

impl Oscillation {
    /// Measured period [s]: twice the mean interval between successive turning points. The
    /// release is left out: the lattice spheroid's terraces make its first half-swing
    /// irregular. None with fewer than three turning points.
    pub fn period(&self) -> Option<f64> {
        let tp = &self.turning_points;
        (tp.len() >= 3).then(|| 2.0 * (tp[tp.len() - 1].time - tp[0].time) / (tp.len() - 1) as f64)
    }

    /// Measured decay rate [1/s] of the swing |D_k − D_(k+1)| between successive turning
    /// points: least-squares slope of its logarithm against time, negated (negative when the
    /// swing grows). None with fewer than three swings.
    pub fn decay_rate(&self) -> Option<f64> {
        let swings: Vec<(f64, f64)> = self
            .turning_points
            .windows(2)
            .map(|w| {
                let amp = (w[0].deformation - w[1].deformation).abs();
                (0.5 * (w[0].time + w[1].time), amp.ln())
            })
            .collect();
        if swings.len() < 3 {
            return None;
        }
        let n = swings.len() as f64;
        let (mt, ml) = swings
            .iter()
            .fold((0.0, 0.0), |(a, b), (t, l)| (a + t / n, b + l / n));
        let (sxy, sxx) = swings.iter().fold((0.0, 0.0), |(a, b), (t, l)| {
            (a + (t - mt) * (l - ml), b + (t - mt) * (t - mt))
        });
        Some(-sxy / sxx)
    }
}

/// Deformation D of the liquid now (module doc), R the volume-equivalent radius [m].
fn deformation(sim: &Simulation, radius: f64) -> f64 {
    let pos = &sim.particles.pos[..sim.particles.n_fluid()];
    let n = pos.len().max(1) as f64;
    let c = pos.iter().sum::<Vec3>() / n;
    let m = pos.iter().fold(Vec3::zeros(), |m, p| {
        let d = p - c;
        m + d.component_mul(&d)
    }) / n;
    (m.z - 0.5 * (m.x + m.y)) / (radius * radius)
}

/// Turning points of a sampled signal with hysteresis `h`: a maximum is recorded once the
/// signal has fallen `h` below it (a minimum once it has risen `h` above it), so sampling
/// noise smaller than `h` makes none. The first sample's own extremum is not listed.
pub fn turning_points(series: &[(f64, f64)], h: f64) -> Vec<TurningPoint> {
    let mut out = Vec::new();
    let Some(&(t0, d0)) = series.first() else {
        return out;
    };
    // Direction of the first swing is unknown until the signal has moved by h.
    let mut rising: Option<bool> = None;
    let mut best = TurningPoint {
        time: t0,
        deformation: d0,
    };
    for &(time, d) in &series[1..] {
        let here = TurningPoint {
            time,
            deformation: d,
        };
        match rising {
            None => {
                if (d - d0).abs() >= h {
                    rising = Some(d > d0);
                    best = here;
                }
            }
            Some(up) => {
                if (up && d > best.deformation) || (!up && d < best.deformation) {
                    best = here;
                } else if (best.deformation - d).abs() >= h {
                    out.push(best);
                    rising = Some(!up);
                    best = here;
                }
            }
        }
    }
    out
}

/// Run the oscillating drop of scenario `sc` for its steps, sampling D every step;
/// `progress` shows a bar on stderr.
pub fn oscillate(sc: Scenario, progress: bool) -> Result<Oscillation, FreeDropError> {
    let liquid = sc.liquid();
    let steps = sc.numerics.steps.unwrap_or(0);
    let dt = sc.numerics.dt;
    // The run's checks: geometry errors name their key, a dt above the capillary or viscous
    // limit is refused with the limit (unless `numerics.allow_unstable_dt`).
    let (mut sim, _) =
        crate::run::prepare(sc, false).map_err(|e| FreeDropError::Build(e.to_string()))?;
    let (l0, n) = (sim.radii.l0, sim.particles.n_fluid());
    let radius = (3.0 * n as f64 / (4.0 * PI)).cbrt() * l0;
    let bar = if progress {
        indicatif::ProgressBar::new(steps)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut series = vec![(0.0, deformation(&sim, radius))];
    for step in 1..=steps {
        sim.step().map_err(FreeDropError::Sim)?;
        bar.inc(1);
        series.push((step as f64 * dt, deformation(&sim, radius)));
    }
    bar.finish_and_clear();
    // Hysteresis: a fifth of the initial deformation, well above the sampling noise.
    let h = 0.2 * series[0].1.abs();
    Ok(Oscillation {
        particles: n,
        radius,
        rayleigh_period: rayleigh_period(liquid.surface_tension, liquid.density, radius),
        lamb_decay_rate: lamb_decay_rate(liquid.viscosity, liquid.density, radius),
        turning_points: turning_points(&series, h),
        series,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rayleigh_and_lamb_for_a_millimetre_water_drop() {
        // ω² = 8 · 0.0728 / (998.2 · 1e-9) = 5.834e5 s⁻², T = 2π/ω = 8.226 ms.
        let t = rayleigh_period(0.0728, 998.2, 1.0e-3);
        assert!((t - 8.226e-3).abs() < 0.005e-3, "{t}");
        // 5 ν / R² with ν = 1e-3 / 998.2 m²/s: 5.009 s⁻¹.
        let k = lamb_decay_rate(1.0e-3, 998.2, 1.0e-3);
        assert!((k - 5.009).abs() < 0.001, "{k}");
        // The spheroid keeps the sphere's volume and has the asked aspect ratio.
        let [a, b, c] = spheroid_axes(1.0, 1.2);
        assert!((a * b * c - 1.0).abs() < 1e-12 && (c / a - 1.2).abs() < 1e-12);
    }

    #[test]
    fn turning_points_of_a_damped_cosine_give_its_period_and_decay() {
        // D = 0.08 e^(−20 t) cos(2π t / 8 ms) + noise of ±0.002, sampled every 0.1 ms.
        let (period, rate) = (8.0e-3, 20.0);
        let series: Vec<(f64, f64)> = (0..300)
            .map(|k| {
                let t = k as f64 * 1.0e-4;
                let noise = 0.002 * ((k * 7919 % 13) as f64 / 6.0 - 1.0);
                let d = 0.08 * (-rate * t).exp() * (2.0 * PI * t / period).cos();
                (t, d + noise)
            })
            .collect();
        let tp = turning_points(&series, 0.2 * 0.08);
        // Minima near 4, 12, 20, 28 ms and maxima near 8, 16, 24 ms.
        assert_eq!(tp.len(), 7, "{tp:?}");
        let osc = Oscillation {
            particles: 0,
            radius: 0.0,
            rayleigh_period: 0.0,
            lamb_decay_rate: 0.0,
            series,
            turning_points: tp,
        };
        let p = osc.period().unwrap();
        assert!((p / period - 1.0).abs() < 0.03, "period {p}");
        let k = osc.decay_rate().unwrap();
        assert!((k / rate - 1.0).abs() < 0.15, "decay {k}");
    }
}
