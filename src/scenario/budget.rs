//! Size budget of a scenario, checked before anything is allocated or built: the particle
//! count from each shape's analytic volume (or a plate's or tank's counts), the lattice
//! points the builder scans, and the number of steps, frames and series rows.
//!
//! Every estimate is computed in `f64`, so a huge or infinite input gives a huge estimate
//! (never an overflow), and every refusal names its key, the estimate and the limit.

use super::{Geometry, Scenario};
use std::f64::consts::PI;

/// Default most particles (fluid + solid) of a run, about 1.2 GB of memory (run
/// `numerics.max_particles`, or `nureru run --max-particles N`, to raise it).
pub const DEFAULT_MAX_PARTICLES: u64 = 10_000_000;
/// Lattice points the geometry builder may scan per allowed particle (a ball is scanned
/// over its bounding cube, a tank over its bounding box).
const SCAN_PER_PARTICLE: f64 = 8.0;
/// Most time steps of a run (its per-step statistics are kept in memory).
pub const MAX_STEPS: f64 = 1e8;
/// Most frames a run writes.
pub const MAX_FRAMES: f64 = 1e5;
/// Most rows of `series.csv`.
pub const MAX_SERIES_ROWS: f64 = 1e7;

type Check = Result<(), (String, String)>;

/// Lattice indices `l0·i` inside `[lo, hi]` (as the builder counts them).
fn lattice_span(lo: f64, hi: f64, l0: f64) -> f64 {
    const EPS: f64 = 1e-6;
    ((hi / l0 + EPS).floor() - (lo / l0 - EPS).ceil() + 1.0).max(0.0)
}

/// Lattice points scanned for a ball of radius `r`: its bounding cube.
fn ball_scan(r: f64, l0: f64) -> f64 {
    (2.0 * r / l0 + 1.0).powi(3)
}

/// (particles, lattice points scanned) of one geometry entry.
fn estimate(g: &Geometry, l0: f64) -> (f64, f64) {
    let ball = |volume: f64, r: f64| (volume / l0 / l0 / l0, ball_scan(r, l0));
    match g {
        Geometry::Box { min, max } => {
            let n: f64 = (0..3).map(|a| lattice_span(min[a], max[a], l0)).product();
            (n, n)
        }
        Geometry::Sphere { radius, .. } => ball(4.0 / 3.0 * PI * radius.powi(3), *radius),
        Geometry::Hemisphere { radius, .. } => ball(2.0 / 3.0 * PI * radius.powi(3), *radius),
        Geometry::Ellipsoid { semi_axes: s, .. } => {
            let r = s[0].max(s[1]).max(s[2]);
            ball(4.0 / 3.0 * PI * s[0] * s[1] * s[2], r)
        }
        Geometry::Cap {
            contact_angle_deg,
            radius,
            volume,
            ..
        } => {
            let th = contact_angle_deg.to_radians();
            let c = th.cos();
            let r = match (radius, volume) {
                (Some(r), _) => *r,
                (None, Some(v)) => crate::cap::cap_radius(*v, th),
                (None, None) => 0.0,
            };
            let v = PI * r.powi(3) * (2.0 - 3.0 * c + c * c * c) / 3.0;
            ball(v, r)
        }
        Geometry::Plate {
            count,
            wall_layers,
            dummy_layers,
            ..
        } => {
            let n = f64::from(count[0])
                * f64::from(count[1])
                * (f64::from(*wall_layers) + f64::from(*dummy_layers));
            (n, n)
        }
        Geometry::Tank {
            min,
            max,
            wall_layers,
            dummy_layers,
            closed,
            ..
        } => {
            let t = f64::from(*wall_layers) + f64::from(*dummy_layers);
            let inner: Vec<f64> = (0..3).map(|a| lattice_span(min[a], max[a], l0)).collect();
            let top = if *closed { t } else { 0.0 };
            let outer = (inner[0] + 2.0 * t) * (inner[1] + 2.0 * t) * (inner[2] + t + top);
            (outer - inner[0] * inner[1] * inner[2], outer)
        }
    }
}

/// A count for messages: plain below a million, else three significant digits.
pub(crate) fn count(n: f64) -> String {
    if n < 1e6 {
        format!("{n:.0}")
    } else {
        format!("{n:.3e}")
    }
}

/// The particle budget: the geometry's estimated particles and scanned lattice points
/// against `numerics.max_particles`. The error names `geometry[i].count` for a plate or
/// tank that holds most of the estimate, else `numerics.l0`.
pub fn check_particles(sc: &Scenario) -> Check {
    let l0 = sc.numerics.l0;
    let max = sc.numerics.max_particles.unwrap_or(DEFAULT_MAX_PARTICLES) as f64;
    let per: Vec<(f64, f64)> = sc.geometry.iter().map(|g| estimate(g, l0)).collect();
    let total: f64 = per.iter().map(|e| e.0).sum();
    let scanned: f64 = per.iter().map(|e| e.1).sum();
    if total <= max && scanned <= SCAN_PER_PARTICLE * max {
        return Ok(());
    }
    let over_scan = total <= max;
    let pick = |e: &(f64, f64)| if over_scan { e.1 } else { e.0 };
    let (gi, big) = per
        .iter()
        .enumerate()
        .max_by(|a, b| pick(a.1).total_cmp(&pick(b.1)))
        .map(|(i, e)| (i, pick(e)))
        .unwrap_or((0, 0.0));
    let g = &sc.geometry[gi];
    let key = match g {
        Geometry::Plate { .. } => format!("geometry[{gi}].count"),
        _ => "numerics.l0".to_string(),
    };
    let what = if over_scan {
        format!(
            "building it scans about {} lattice points (geometry[{gi}]: {}), above {} \
             ({}× the particle limit)",
            count(scanned),
            count(big),
            count(SCAN_PER_PARTICLE * max),
            SCAN_PER_PARTICLE
        )
    } else {
        format!(
            "the geometry would make about {} particles (geometry[{gi}]: {}), above the limit \
             of {}",
            count(total),
            count(big),
            count(max)
        )
    };
    Err((
        key,
        format!(
            "at l0 = {l0:e} m {what}; check numerics.l0 and the shapes' sizes, or raise \
             numerics.max_particles (`nureru run --max-particles N`) on a machine with the memory"
        ),
    ))
}

/// Estimated number of steps of `sc` and the key it comes from.
fn steps_of(sc: &Scenario) -> (f64, &'static str) {
    let n = &sc.numerics;
    match (n.steps, n.end_time) {
        (Some(s), _) => (s as f64, "numerics.steps"),
        (None, Some(t)) => (t / n.dt, "numerics.end_time"),
        (None, None) => (0.0, "numerics.steps"),
    }
}

/// The run-length budget: steps, frames and series rows. The error names
/// `numerics.steps` or `numerics.end_time` (with dt), `output.frame_interval` or
/// `output.series_every`.
pub fn check_run_length(sc: &Scenario) -> Check {
    let n = &sc.numerics;
    let (steps, key) = steps_of(sc);
    if steps.is_nan() || steps > MAX_STEPS {
        let how = match n.end_time {
            Some(t) if n.steps.is_none() => format!("end_time / dt = {t:e} s / {:e} s is", n.dt),
            _ => "is".to_string(),
        };
        return Err((
            key.into(),
            format!(
                "{how} about {} steps, above the limit of {} steps; check numerics.end_time, \
                 numerics.steps and numerics.dt",
                count(steps),
                count(MAX_STEPS)
            ),
        ));
    }
    let fi = sc.output.frame_interval;
    if fi > 0.0 {
        let frames = (steps * n.dt / fi).min(steps);
        if frames > MAX_FRAMES {
            return Err((
                "output.frame_interval".into(),
                format!(
                    "{fi:e} s over {:e} s of simulated time is about {} frames, above the limit \
                     of {}",
                    steps * n.dt,
                    count(frames),
                    count(MAX_FRAMES)
                ),
            ));
        }
    }
    let rows = steps / sc.output.series_every.max(1) as f64;
    if rows > MAX_SERIES_ROWS {
        return Err((
            "output.series_every".into(),
            format!(
                "a row every {} steps of {} is about {} rows of series.csv, above the limit of {}",
                sc.output.series_every,
                count(steps),
                count(rows),
                count(MAX_SERIES_ROWS)
            ),
        ));
    }
    Ok(())
}
