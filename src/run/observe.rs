//! What a run measures besides its own counters, as observers the run loop calls: the surge
//! front of a dam break, the drop's contact angles with the equilibrium stop, the energy
//! budget of a drop released at rest, and the model's surface energy. Each adds its columns
//! to series.csv and its figures to summary.json; the loop knows none of them.

use super::energy::EnergyBudget;
use super::equilibrium::Monitor;
use super::summary::Summary;
use super::{ANGLE_KEYS, drop_angles};
use crate::measure;
use crate::scenario::MeasureSpec;
use crate::step::{Simulation, StepStats};

/// What an observer says of the run at a series row.
pub(super) enum Verdict {
    /// Go on.
    Go,
    /// Stop before this row is written, with this status and message.
    Stop(&'static str, String),
}

/// A measurement of the run, called by the loop.
pub(super) trait Observer {
    /// Its series.csv columns (none by default).
    fn columns(&self) -> Vec<String> {
        Vec::new()
    }
    /// After every step.
    fn after_step(&mut self, _sim: &Simulation, _st: &StepStats) {}
    /// Its values at a series row (one per column), or why the run must stop first.
    fn row(&mut self, _sim: &mut Simulation, _row: &mut Vec<f64>) -> Verdict {
        Verdict::Go
    }
    /// After a row is written: a reason to stop now (the message), if any.
    fn settled(&self, _sim: &Simulation) -> Option<String> {
        None
    }
    /// Its figures at the end.
    fn finish(&self, _sim: &Simulation, _summary: &mut Summary) {}
}

/// The dam break's surge front (`[measure] surge_front`).
pub(super) struct SurgeFront;

impl Observer for SurgeFront {
    fn columns(&self) -> Vec<String> {
        vec!["surge_front_m".into()]
    }

    fn row(&mut self, sim: &mut Simulation, row: &mut Vec<f64>) -> Verdict {
        row.push(measure::surge_front(sim));
        Verdict::Go
    }

    fn finish(&self, sim: &Simulation, summary: &mut Summary) {
        summary
            .measurements
            .insert("surge_front_m".into(), measure::surge_front(sim));
    }
}

/// The drop's contact angles, the surface force's cumulative work, and the equilibrium
/// stop (`[measure] contact_angle`, `equilibrium`).
pub(super) struct ContactAngle {
    spec: MeasureSpec,
    wall_top: Option<f64>,
    fluid_at_start: usize,
    monitor: Monitor,
    work: f64,
}

impl ContactAngle {
    /// For a run measured by `spec` on a plate whose top wall layer is at `wall_top`.
    pub(super) fn new(spec: &MeasureSpec, sim: &Simulation, wall_top: Option<f64>) -> Self {
        Self {
            spec: spec.clone(),
            wall_top,
            fluid_at_start: sim.particles.n_fluid(),
            monitor: Monitor::default(),
            work: 0.0,
        }
    }
}

impl Observer for ContactAngle {
    fn columns(&self) -> Vec<String> {
        let mut c: Vec<String> = ANGLE_KEYS.iter().map(|k| k.to_string()).collect();
        c.push("surface_work_j".into());
        c
    }

    fn after_step(&mut self, _sim: &Simulation, st: &StepStats) {
        self.work += st.surface_work_j.0 + st.surface_work_j.1;
    }

    fn row(&mut self, sim: &mut Simulation, row: &mut Vec<f64>) -> Verdict {
        let (n, at_start) = (sim.particles.n_fluid(), self.fluid_at_start);
        if 2 * n < at_start {
            // A drop that lost half its liquid is no longer the drop being measured: the
            // wetting forces threw it off the plate. An equilibrium of the remnant would be
            // a false result, so the run stops as failed.
            return Verdict::Stop(
                "diverged",
                format!(
                    "the drop lost {} of its {at_start} particles by t = {:.4e} s (step {}): \
                     the liquid left the plate and the domain, so no contact angle is measured",
                    at_start - n,
                    sim.time,
                    sim.steps
                ),
            );
        }
        let a = drop_angles(sim, self.wall_top);
        self.monitor.push(sim.time, sim.kinetic_energy(), a);
        row.extend([a.half, a.fit, a.volume].map(|v| v.unwrap_or(f64::NAN)));
        row.push(self.work);
        Verdict::Go
    }

    fn settled(&self, sim: &Simulation) -> Option<String> {
        (self.spec.equilibrium && self.monitor.settled(&self.spec, sim.time)).then(|| {
            format!(
                "stopped at equilibrium at t = {:.4} s (step {})",
                sim.time, sim.steps
            )
        })
    }

    fn finish(&self, _sim: &Simulation, summary: &mut Summary) {
        if self.monitor.last_on_plate() == Some(false) && summary.message.is_none() {
            summary.message = Some(
                "no contact angle at the end: the drop was not on the plate (it jumped off)".into(),
            );
        }
        let a = self.monitor.final_angles(self.spec.equilibrium_window);
        for (k, v) in ANGLE_KEYS.iter().zip([a.half, a.fit, a.volume]) {
            if let Some(v) = v {
                summary.measurements.insert(k.to_string(), v);
            }
        }
    }
}

/// The energy budget of a drop released at rest (`run::energy`): its peak kinetic energy
/// and the surface force's work against the free energy it can release.
pub(super) struct Budget(pub(super) EnergyBudget);

impl Observer for Budget {
    fn after_step(&mut self, sim: &Simulation, st: &StepStats) {
        self.0
            .record(sim.time, sim.kinetic_energy(), st.surface_work_j);
    }

    fn finish(&self, _sim: &Simulation, summary: &mut Summary) {
        summary.energy_budget = Some(self.0.clone());
    }
}

/// The model's surface energy beside the gravitational and total energy, for models that
/// derive from one.
pub(super) struct Energy;

impl Observer for Energy {
    fn columns(&self) -> Vec<String> {
        ["surface_energy_j", "gravity_energy_j", "total_energy_j"]
            .map(String::from)
            .to_vec()
    }

    fn row(&mut self, sim: &mut Simulation, row: &mut Vec<f64>) -> Verdict {
        // The lists of the positions now (the next step would build the same ones).
        sim.search_neighbours();
        let (s, g) = (
            sim.surface_energy().unwrap_or(f64::NAN),
            sim.gravity_energy(),
        );
        row.extend([s, g, sim.kinetic_energy() + s + g]);
        Verdict::Go
    }
}
