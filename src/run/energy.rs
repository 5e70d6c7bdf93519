//! Energy budget of a drop on a plate: the kinetic energy the run reached against the most
//! that the drop's surfaces and gravity can release, and the work the surface forces did.
//!
//! A drop released at rest can only move on the free energy it loses: going from its
//! initial cap to the cap of its equilibrium angle (the minimum of the surface free energy
//! at fixed volume, Young's eq. (5), docs/method.md §12), plus the fall of its centre of mass
//! to the wall at most. Viscosity only removes energy, so in any physical model the kinetic
//! energy stays below that bound at all times. A run whose kinetic energy exceeds it has
//! forces that do work no surface energy pays for: spurious currents
//! (docs/known-problems.md), or a contact-line force that is too strong. The work of the
//! surface force is kept per class (wetting targets, docs/method.md §11.3, and every other
//! particle) to show where it goes in. The budget as computed: docs/method.md §14.

use crate::cap::cap_volume;
use serde::Serialize;

/// Surface free energy [J] of a spherical cap of volume `v` [m³] and contact angle `theta`
/// [rad] on a solid of Young angle `theta_y`, relative to the dry solid:
/// γ_l A_lg + (γ_sl − γ_s) A_sl = γ_l (A_lg − cos θ_Y A_sl), with γ_s − γ_sl = γ_l cos θ_Y
/// (eq. 5). Its minimum over θ at fixed volume is at θ = θ_Y.
pub fn cap_surface_energy(gamma_l: f64, v: f64, theta: f64, theta_y: f64) -> f64 {
    // Base radius a of the cap of volume v: the cap volume grows as a³ at fixed θ.
    let a = (v / cap_volume(1.0, theta)).cbrt();
    let r = a / theta.sin();
    let lg = 2.0 * std::f64::consts::PI * r * r * (1.0 - theta.cos());
    let sl = std::f64::consts::PI * a * a;
    gamma_l * (lg - theta_y.cos() * sl)
}

/// The budget of one run (`summary.json` key `energy_budget`).
#[derive(Debug, Clone, Serialize, Default)]
pub struct EnergyBudget {
    /// Surface free energy the drop can release [J]: its initial cap (volume-consistent angle
    /// at the start) against the cap at the equilibrium angle.
    pub surface_release_j: f64,
    /// Potential energy gravity can release at most [J]: m g times the initial height of the
    /// centre of mass above the wall surface.
    pub gravity_release_j: f64,
    /// The bound: the sum of the two.
    pub release_bound_j: f64,
    /// Largest kinetic energy of the liquid during the run [J], and when.
    pub kinetic_peak_j: f64,
    /// Time of the peak [s].
    pub kinetic_peak_time_s: f64,
    /// Peak kinetic energy over the bound: above 1, forces did work no energy paid for.
    pub kinetic_peak_ratio: f64,
    /// Work done by the surface force on the wetting targets [J] (0 for models without the
    /// classification).
    pub surface_work_target_j: f64,
    /// Work done by the surface force on every other liquid particle [J].
    pub surface_work_other_j: f64,
    /// All the surface force's work over the bound. A surface force that derives from the
    /// surface energy does work only by spending it, so above 1 the force pumps energy into
    /// the flow (which viscosity and the pinned inner particles then remove).
    pub surface_work_ratio: f64,
}

impl EnergyBudget {
    /// The budget of a drop of volume `v` whose initial cap angle is `theta0` and whose
    /// equilibrium angle is `theta_eq` (radians), with a centre of mass `height` above the
    /// wall surface, mass `mass` and gravity `g` (m/s², positive towards the wall). None
    /// when the bound does not exist: no equilibrium angle in (0°, 180°), or gravity
    /// along the plate (a drop may then slide forever).
    pub fn new(
        gamma_l: f64,
        (v, mass, height): (f64, f64, f64),
        (theta0, theta_eq): (f64, f64),
        g: [f64; 3],
    ) -> Option<Self> {
        let angles_ok = |t: f64| t > 0.0 && t < std::f64::consts::PI;
        if !(angles_ok(theta0) && angles_ok(theta_eq) && gamma_l > 0.0 && v > 0.0) {
            return None;
        }
        if g[0] != 0.0 || g[1] != 0.0 {
            return None;
        }
        let surface = cap_surface_energy(gamma_l, v, theta0, theta_eq)
            - cap_surface_energy(gamma_l, v, theta_eq, theta_eq);
        let gravity = mass * (-g[2]).max(0.0) * height.max(0.0);
        Some(Self {
            surface_release_j: surface,
            gravity_release_j: gravity,
            release_bound_j: surface + gravity,
            ..Self::default()
        })
    }

    /// Record the kinetic energy at `time` and one step's surface work (targets, others).
    pub fn record(&mut self, time: f64, kinetic: f64, work: (f64, f64)) {
        if kinetic > self.kinetic_peak_j {
            self.kinetic_peak_j = kinetic;
            self.kinetic_peak_time_s = time;
            self.kinetic_peak_ratio = kinetic / self.release_bound_j;
        }
        self.surface_work_target_j += work.0;
        self.surface_work_other_j += work.1;
        self.surface_work_ratio =
            (self.surface_work_target_j + self.surface_work_other_j) / self.release_bound_j;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's drop: 2,094.4 l0³ at l0 = 0.1 mm.
    const V: f64 = 2.0944e-9;
    const GAMMA: f64 = 0.0728;

    /// Young's law from the energy: at fixed volume the cap energy is smallest at the Young
    /// angle (scanned in 0.05° steps), on hydrophilic and hydrophobic solids.
    #[test]
    fn cap_energy_is_smallest_at_the_young_angle() {
        for young in [30.2f64, 71.8, 90.0, 130.0, 150.0] {
            let e = |deg: f64| cap_surface_energy(GAMMA, V, deg.to_radians(), young.to_radians());
            let best = (20..3580)
                .map(|k| k as f64 * 0.05)
                .min_by(|a, b| e(*a).total_cmp(&e(*b)))
                .unwrap();
            assert!(
                (best - young).abs() <= 0.05,
                "Young {young}°: minimum at {best}°"
            );
        }
    }

    /// Hand values: a hemisphere (90°) has γ_l (2πR² − cos θ_Y πR²) with R = (3V/2π)^⅓, and
    /// the releases of the paper's drop from its hemisphere to 30.2° and to 130°.
    #[test]
    fn cap_energy_matches_closed_forms() {
        let r = (3.0 * V / (2.0 * std::f64::consts::PI)).cbrt();
        let pi = std::f64::consts::PI;
        let t130 = 130f64.to_radians();
        let hemi = cap_surface_energy(GAMMA, V, pi / 2.0, t130);
        let want = GAMMA * pi * r * r * (2.0 - t130.cos());
        assert!((hemi / want - 1.0).abs() < 1e-12, "{hemi} vs {want}");
        for (young, release) in [(30.2f64, 1.2358e-7), (130.0, 4.4792e-8)] {
            let b = EnergyBudget::new(
                GAMMA,
                (V, 0.0, 0.0),
                (pi / 2.0, young.to_radians()),
                [0.0; 3],
            )
            .unwrap();
            assert!(
                (b.surface_release_j / release - 1.0).abs() < 1e-4,
                "Young {young}°: {:e} J vs {release:e} J",
                b.surface_release_j
            );
        }
    }

    /// No bound without an equilibrium angle, or with gravity along the plate; the peak
    /// and the work are recorded.
    #[test]
    fn bound_exists_only_for_a_resting_cap() {
        let pi = std::f64::consts::PI;
        let g = [0.0, 0.0, -9.81];
        assert!(EnergyBudget::new(GAMMA, (V, 1e-6, 1e-4), (pi / 2.0, 0.0), g).is_none());
        assert!(EnergyBudget::new(GAMMA, (V, 1e-6, 1e-4), (pi / 2.0, pi), g).is_none());
        let tilted = [1.0, 0.0, -9.0];
        assert!(EnergyBudget::new(GAMMA, (V, 1e-6, 1e-4), (pi / 2.0, 1.0), tilted).is_none());
        let mut b = EnergyBudget::new(GAMMA, (V, 2e-6, 3e-4), (pi / 2.0, 1.0), g).unwrap();
        assert!((b.gravity_release_j - 2e-6 * 9.81 * 3e-4).abs() < 1e-20);
        b.record(0.1, 1e-8, (1e-9, 2e-9));
        b.record(0.2, 5e-9, (1e-9, 0.0));
        assert_eq!((b.kinetic_peak_j, b.kinetic_peak_time_s), (1e-8, 0.1));
        assert!((b.kinetic_peak_ratio - 1e-8 / b.release_bound_j).abs() < 1e-15);
        assert!((b.surface_work_target_j - 2e-9).abs() < 1e-20);
        assert!((b.surface_work_other_j - 2e-9).abs() < 1e-20);
        assert!((b.surface_work_ratio - 4e-9 / b.release_bound_j).abs() < 1e-15);
    }
}
