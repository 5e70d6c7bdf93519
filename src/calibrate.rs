//! The free-drop Laplace check of docs/method.md §11.6 and the relaxed-drop part of
//! the surface-tension calibration (`nureru calibrate`).
//!
//! The lattice-sphere factor k_cal (`natsume2022::calibration_factor`) makes the *static*
//! surface force of a sphere equal to 2γ_l/R. In a run, the MPS projection turns only part of
//! that force into pressure: surface particles are Dirichlet (P = 0) particles, so the force
//! they carry is partly taken up by the collision model instead of the PPE. docs/method.md §11.6
//! allows the calibration to be measured on a relaxed droplet instead; `[wetting]
//! calibration_relaxed` is that second factor, measured once with [`free_drop`] on the
//! R = 10 l0 drop at the default numerics and stored as [`RELAXED_FACTOR`].

use crate::particles::Vec3;
use crate::scenario::{Scenario, ScenarioError, WettingModel};
use crate::step::{SimError, Simulation};

pub use crate::models::surface_tension::natsume2022::RELAXED_FACTOR;

/// What a free drop shows: the mean pressure of the liquid within 5 l0 of its centre, the
/// Laplace pressure 2γ_l/R of its volume-equivalent radius, and the shape of its surface.
#[derive(Debug, Clone)]
pub struct FreeDrop {
    /// Liquid particles.
    pub particles: usize,
    /// Mean core pressure over the averaged steps [Pa].
    pub core_pressure: f64,
    /// 2γ_l/R with R = (3 N / 4π)^{1/3} l0 [Pa].
    pub laplace: f64,
    /// Standard deviation / mean of the surface particles' distances from the centre at the end.
    pub radius_spread: f64,
    /// Smallest and largest surface distance from the centre at the end [l0].
    pub radius_range_l0: (f64, f64),
    /// The calibration_relaxed the drop was run with.
    pub relaxed_factor: f64,
    /// Spurious currents at the end: root-mean-square and largest liquid speed [m/s]
    /// (a drop at rest has none; docs/method.md §11.6 expects the drop to stay still).
    pub speed_rms_max: (f64, f64),
    /// The drop every `every` steps (empty when not asked for).
    pub series: Vec<Sample>,
}

/// The free drop at one step: how far from rest and from round it is.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    /// Steps done.
    pub step: u64,
    /// Root-mean-square and largest liquid speed [m/s].
    pub speed_rms_max: (f64, f64),
    /// Kinetic energy over the surface energy γ_l 4πR² of the volume-equivalent sphere
    /// (0 without surface tension).
    pub kinetic_over_surface: f64,
    /// Work the surface force has done so far (its power m a·u dt, [`crate::step::StepStats`])
    /// over the same surface energy: a force that derives from the surface energy could not
    /// exceed the energy the drop loses, ~0 for a drop that starts round.
    pub work_over_surface: f64,
    /// Kinetic energy the predictor, the collisions and the pressure correction have added so
    /// far ([`crate::step::StepStats::kinetic_gain_j`]), over the same surface energy: which
    /// stage feeds the spurious currents and which takes the energy out.
    pub stage_gain_over_surface: [f64; 3],
    /// Standard deviation / mean of the surface particles' distances from the centre.
    pub radius_spread: f64,
    /// Largest / smallest eigenvalue of the liquid's inertia tensor about its centre (1 for
    /// a sphere; a drop oscillating in its l = 2 mode moves away from 1).
    pub anisotropy: f64,
}

/// Centre of mass of the liquid.
fn centre(sim: &Simulation) -> Vec3 {
    let n = sim.particles.n_fluid();
    sim.particles.pos[..n].iter().sum::<Vec3>() / n as f64
}

/// Surface radii (spread, smallest, largest [m]) and inertia anisotropy of the drop now.
fn shape(sim: &Simulation, l0: f64) -> (f64, f64, f64, f64) {
    let nf = sim.particles.n_fluid();
    let pos = &sim.particles.pos[..nf];
    let c = centre(sim);
    // The drop's own surface: satellites that left the main body are not its shape.
    let body = crate::measure::main_body(pos, 1.5 * l0);
    // The wetting model's surface particles; for a model that does not classify, the
    // pressure's free-surface particles, or, on a core with no Dirichlet rows, those whose
    // number density is below 0.97 n0 (the usual free-surface test).
    let dirichlet = sim.free_surface.iter().any(|&f| f);
    let on_surface = |i: usize| match sim.surface.class.get(i) {
        Some(k) => k.is_surface(),
        None if dirichlet => sim.free_surface[i],
        None => sim.number_density.get(i).is_some_and(|&n| n < 0.97),
    };
    let radii: Vec<f64> = body
        .iter()
        .filter(|&&i| on_surface(i))
        .map(|&i| (pos[i] - c).norm())
        .collect();
    let m = radii.len().max(1) as f64;
    let mean = radii.iter().sum::<f64>() / m;
    let sd = (radii.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / m).sqrt();
    let (lo, hi) = radii
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &r| (a.min(r), b.max(r)));
    let inertia = pos.iter().fold(nalgebra::Matrix3::zeros(), |m, p| {
        let d = (p - c) / l0;
        m + d * d.transpose()
    });
    let ev = inertia.symmetric_eigenvalues();
    (sd / mean, lo, hi, ev.max() / ev.min())
}

/// Root-mean-square and largest liquid speed [m/s].
fn speeds(sim: &Simulation) -> (f64, f64) {
    let nf = sim.particles.n_fluid();
    let v = &sim.particles.vel[..nf];
    let rms = (v.iter().map(|u| u.norm_squared()).sum::<f64>() / nf.max(1) as f64).sqrt();
    (rms, sim.max_speed())
}

impl FreeDrop {
    /// The `calibration_relaxed` that would make this drop's core pressure 2γ_l/R (first
    /// order: the core pressure is proportional to the force scale).
    pub fn suggested_factor(&self) -> f64 {
        self.relaxed_factor * self.laplace / self.core_pressure
    }
}

/// The reference free drop: a lattice sphere of radius `radius_l0` l0 of water without gravity
/// or walls under the `natsume` model, at l0 = 0.1 mm and dt = 0.01 ms, `overrides` in
/// `--set` syntax applied on top (e.g. `wetting.calibration_relaxed=1`).
pub fn reference_scenario(
    radius_l0: f64,
    steps: u64,
    overrides: &[String],
) -> Result<Scenario, ScenarioError> {
    let text = format!(
        "name = \"free-drop\"\n\
         description = \"free water drop of radius {radius_l0} l0 without gravity (docs/method.md section 11.6)\"\n\
         [numerics]\nl0 = 1.0e-4\ndt = 1.0e-5\nsteps = {steps}\ngravity = [0.0, 0.0, 0.0]\n\
         [fluid]\nmaterial = \"water\"\n[wetting]\nmodel = \"natsume\"\nyoung_angle_deg = 90.0\n\
         [[geometry]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = {:e}\n\
         [domain]\nmargin = 20.0\n",
        radius_l0 * 1.0e-4
    );
    Scenario::from_toml_with_overrides(&text, "free-drop.toml", overrides)
}

/// Run a free drop for its scenario's steps and average the core pressure from step
/// `average_from` on; with `every` > 0 keep a [`Sample`] every that many steps; `progress`
/// shows a bar on stderr.
pub fn free_drop(
    sc: Scenario,
    average_from: u64,
    every: u64,
    progress: bool,
) -> Result<FreeDrop, FreeDropError> {
    let gamma = sc
        .resolve_wetting()
        .map_err(|(k, m)| FreeDropError::Build(format!("{k}: {m}")))?
        .map_or(0.0, |w| w.gamma_l);
    let relaxed_factor = match &sc.wetting.model {
        WettingModel::Natsume(p) => p.calibration_relaxed,
        _ => crate::models::surface_tension::natsume2022::RELAXED_FACTOR,
    };
    let steps = sc.numerics.steps.unwrap_or(0);
    // The run's geometry and dt checks (a dt above a stability limit names the limit).
    let (mut sim, _) =
        crate::run::prepare(sc, false).map_err(|e| FreeDropError::Build(e.to_string()))?;
    let (l0, n) = (sim.radii.l0, sim.particles.n_fluid());
    let r_eq = (3.0 * n as f64 / (4.0 * std::f64::consts::PI)).cbrt() * l0;
    let bar = if progress {
        indicatif::ProgressBar::new(steps)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let (mut sum, mut count) = (0.0, 0usize);
    let surface_energy = gamma * 4.0 * std::f64::consts::PI * r_eq * r_eq;
    let mut series = Vec::new();
    let (mut work, mut gain) = (0.0, [0.0; 3]);
    for step in 0..steps {
        let st = sim.step().map_err(FreeDropError::Sim)?;
        work += st.surface_work_j.0 + st.surface_work_j.1;
        for (g, d) in gain.iter_mut().zip(st.kinetic_gain_j) {
            *g += d;
        }
        bar.inc(1);
        if every > 0 && (step + 1) % every == 0 {
            let (radius_spread, _, _, anisotropy) = shape(&sim, l0);
            let per_surface = |e: f64| if gamma > 0.0 { e / surface_energy } else { 0.0 };
            series.push(Sample {
                step: step + 1,
                speed_rms_max: speeds(&sim),
                kinetic_over_surface: per_surface(sim.kinetic_energy()),
                work_over_surface: per_surface(work),
                stage_gain_over_surface: gain.map(per_surface),
                radius_spread,
                anisotropy,
            });
        }
        if step >= average_from {
            let c = centre(&sim);
            for i in 0..sim.particles.n_fluid() {
                if (sim.particles.pos[i] - c).norm() < 5.0 * l0 {
                    sum += sim.particles.press[i];
                    count += 1;
                }
            }
        }
    }
    bar.finish_and_clear();
    let (radius_spread, lo, hi, _) = shape(&sim, l0);
    Ok(FreeDrop {
        speed_rms_max: speeds(&sim),
        particles: n,
        core_pressure: sum / count.max(1) as f64,
        laplace: 2.0 * gamma / r_eq,
        radius_spread,
        radius_range_l0: (lo / l0, hi / l0),
        relaxed_factor,
        series,
    })
}

/// Why a free drop could not be measured.
#[derive(Debug, thiserror::Error)]
pub enum FreeDropError {
    /// The scenario's wetting or particles could not be resolved.
    #[error("the free drop could not be built: {0}")]
    Build(String),
    /// The drop diverged.
    #[error("the free drop diverged: {0}")]
    Sim(SimError),
}
