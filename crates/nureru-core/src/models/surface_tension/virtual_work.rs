//! Static virtual-work test of a wetting model: which contact angle does its force field
//! *want* on a lattice drop, before any dynamics (no time step, pressure, pinning or noise)?
//!
//! A lattice spherical cap of angle θ (the volume of a hemisphere of radius R, R = 10 l0 for
//! docs/method.md §13's drop, standing on the wall plane) sits on a flat plate (1 wall + 3 dummy layers). The
//! volume-preserving spreading mode `x → (s x, s y, z / s²)` about the wall plane (half-way
//! between the wall's top layer and the first liquid layer) has the velocity field
//! `v = (x, y, −2 z)`, which is divergence-free: a pressure does no work on it. For a
//! continuous cap, the surface energy γ_l (A_lg − cos θ_Y A_sl) (Young, eq. 5) gives
//! `dA_sl/ds = 2π a²` and `dA_lg/ds = ∫ (3 n_z² − 1) dA = 2π a² cos θ` at s = 1, so the
//! virtual work of the surface forces is
//!
//! `Q = −dE/ds = 2π a² γ_l (cos θ_Y − cos θ)`:
//!
//! negative below θ_Y (the drop wants to retract), positive above it (spread), zero at the
//! Young angle. [`CapOnPlate::spreading_work`] measures `Q / (2π a² γ_l)` for a model's force
//! field; its sign change over θ ([`preferred_angle`]) is the angle the model's forces hold a
//! drop at, to compare with θ_Y. `experiments/cap_work.rs` prints the whole table.

use super::adhesion::AdhesionForce;
use super::classify::{Classifier, Local, brute_force_lists};
use super::ishii_sugii2012;
use super::kondo2007::KondoForce;
use super::natsume2022::{Energies, NatsumeForce};
use crate::kernel::LatticeConstants;
use crate::models::kitazaki_hata1972::{find, gamma_sl, synthetic_dispersive_solid};
use crate::operators::Cloud;
use crate::particles::{Kind, Vec3};

/// Radius of docs/method.md §13's hemisphere at the paper's resolution [l0].
pub const REFERENCE_RADIUS: f64 = 10.0;

/// Cap angles the preferred angle is searched over: 20°, 30°, …, 160°.
pub fn cap_angles() -> Vec<f64> {
    (2..=16).map(|k| 10.0 * k as f64).collect()
}

/// `Q / (2π a² γ_l)` of a continuous cap of angle `theta_deg` on a solid of Young angle
/// `young_deg`: cos θ_Y − cos θ.
pub fn exact_spreading_work(theta_deg: f64, young_deg: f64) -> f64 {
    young_deg.to_radians().cos() - theta_deg.to_radians().cos()
}

/// The angle where `Q` changes from negative to positive between two samples (θ, Q) in
/// increasing θ, by linear interpolation: a stable equilibrium of the forces. The first one
/// found, or `None` if Q keeps its sign.
pub fn preferred_angle(samples: &[(f64, f64)]) -> Option<f64> {
    samples.windows(2).find_map(|w| {
        let ((t0, q0), (t1, q1)) = (w[0], w[1]);
        (q0 < 0.0 && q1 >= 0.0).then(|| t0 + (t1 - t0) * q0 / (q0 - q1))
    })
}

/// A static lattice cap on a plate, l0 = 1, with its neighbour lists and classification.
pub struct CapOnPlate {
    /// Liquid positions first (`n_fluid` of them), then the plate.
    pub pos: Vec<Vec3>,
    /// Kinds, in the order of `pos`.
    pub kind: Vec<Kind>,
    /// Number of liquid particles.
    pub n_fluid: usize,
    /// Base radius a of the cap: the outermost first-layer particle's distance from the axis
    /// plus half a spacing [l0].
    pub base_radius: f64,
    all: Vec<Vec<u32>>,
    locals: Vec<Local>,
    classifier: Classifier,
}

/// Lattice points k ≥ 0 inside the cap of angle `theta_deg` with the volume of a hemisphere
/// of radius `radius` [l0], standing on the wall plane z = −½ (centre at z = −½ − R cos θ).
/// Each point is the centre of an l0³ cell, so the count is the volume. (docs/method.md §11.4 puts
/// the base plane at k = 0, which adds half a layer: 22 % more particles at 30°.)
pub fn lattice_cap(theta_deg: f64, radius: f64) -> Vec<Vec3> {
    lattice_cap_at(theta_deg, radius, (0.0, 0.0))
}

/// [`lattice_cap`] with the cap's axis at `(x, y)` [l0] instead of the origin: another cut of
/// the lattice's terraces (`experiments/cap_energy.rs` averages over them).
pub fn lattice_cap_at(theta_deg: f64, radius: f64, (x, y): (f64, f64)) -> Vec<Vec3> {
    let volume = 2.0 / 3.0 * std::f64::consts::PI * radius.powi(3);
    let t = theta_deg.to_radians();
    let shape = std::f64::consts::PI / 3.0 * (2.0 + t.cos()) * (1.0 - t.cos()).powi(2);
    let rc = (volume / shape).cbrt();
    let centre = Vec3::new(x, y, -0.5 - rc * t.cos());
    let n = rc.ceil() as i64 + 1 + (x.abs().max(y.abs()).ceil() as i64);
    let top = (centre.z + rc).ceil() as i64;
    let mut pos = Vec::new();
    for k in 0..=top {
        for j in -n..=n {
            for i in -n..=n {
                let p = Vec3::new(i as f64, j as f64, k as f64);
                if (p - centre).norm() < rc {
                    pos.push(p);
                }
            }
        }
    }
    pos
}

impl CapOnPlate {
    /// The cap of angle `theta_deg` (the volume of a hemisphere of radius `radius` [l0]) on a
    /// plate reaching 6 l0 beyond its base, classified with the detection parameters of
    /// `spec` (lengths in l0).
    pub fn new(theta_deg: f64, radius: f64, spec: &Reading) -> Self {
        let liquid = lattice_cap(theta_deg, radius);
        let base_radius = liquid
            .iter()
            .filter(|p| p.z == 0.0)
            .map(|p| p.x.hypot(p.y))
            .fold(0.0, f64::max)
            + 0.5;
        let n_fluid = liquid.len();
        let (mut pos, mut kind) = (liquid, vec![Kind::Fluid; n_fluid]);
        let half = (base_radius + 6.0).ceil() as i64;
        for k in 1..=4 {
            let layer = if k == 1 { Kind::Wall } else { Kind::Dummy };
            for j in -half..=half {
                for i in -half..=half {
                    pos.push(Vec3::new(i as f64, j as f64, -(k as f64)));
                    kind.push(layer);
                }
            }
        }
        let classifier = spec.classifier;
        let all = brute_force_lists(&pos, n_fluid, classifier.re_st.max(3.1));
        let near = brute_force_lists(&pos, n_fluid, 2.1);
        let grad = LatticeConstants::compute(1.0, 2.1);
        let cloud = Cloud {
            pos: &pos,
            kind: &kind,
        };
        let locals = classifier.classify_all(n_fluid, |i| &all[i], |i| &near[i], &cloud, &grad);
        Self {
            pos,
            kind,
            n_fluid,
            base_radius,
            all,
            locals,
            classifier,
        }
    }

    fn cloud(&self) -> Cloud<'_> {
        Cloud {
            pos: &self.pos,
            kind: &self.kind,
        }
    }

    /// Forces [γ_l l0] of the `natsume` model with γ_l = 1 on the synthetic dispersive solid
    /// of Young angle `young_deg` (docs/method.md §12, with water's dispersion share), the
    /// Heaviside width of `spec`, scaled by the static lattice-sphere calibration only
    /// (`calibration_relaxed` is a dynamic factor; a common scale does not move the
    /// preferred angle).
    pub fn natsume_forces(&self, spec: &Reading, young_deg: f64) -> Vec<Vec3> {
        let model = NatsumeForce::new(
            self.classifier,
            synthetic_energies(young_deg),
            Some(1.0),
            spec.heaviside_width,
        )
        .along_normal(spec.along_normal);
        // F^surf [N/m³] times V0 = l0³ = 1.
        self.eq37_forces(|_, l| model.potential_force(l))
    }

    /// Eq. (37) on the cap with F_i from `potential` (given each liquid particle's index and
    /// classification; `None` for no force): how `experiments/cap_work.rs` tries other
    /// readings of eqs. (30)–(36).
    pub fn eq37_forces(
        &self,
        potential: impl Fn(usize, &Local) -> Option<Vec3> + Sync,
    ) -> Vec<Vec3> {
        ishii_sugii2012::forces(
            &self.locals,
            |i| self.locals[i].n_in(),
            |i| potential(i, &self.locals[i]),
            |i| &self.all[i],
            &self.cloud(),
            (1.0, self.classifier.re_st),
        )
        .0
    }

    /// α0 = |S_l|^flat of the classifier (l0 = 1), for α/α0 of eq. (39).
    pub fn alpha0(&self) -> f64 {
        self.classifier.alpha0
    }

    /// Forces [γ_l l0] of the `kondo` baseline (γ_l = 1, prescribed angle `young_deg`,
    /// uncalibrated as in the runs) on every liquid particle.
    pub fn kondo_forces(&self, young_deg: f64) -> Vec<Vec3> {
        let model = KondoForce::new(1.0, young_deg, 1.0, self.classifier.re_st);
        let c = self.cloud();
        (0..self.n_fluid)
            .map(|i| model.force(i, &self.all[i], &c))
            .collect()
    }

    /// Forces [γ_l l0] of the `adhesion` model (γ_l = 1) on a solid whose work of adhesion
    /// is W_a = γ_l (1 + cos θ_Y) (eq. 28 with Young's law).
    pub fn adhesion_forces(&self, young_deg: f64) -> Vec<Vec3> {
        let w_a = 1.0 + young_deg.to_radians().cos();
        let model = AdhesionForce::new(1.0, &vec![w_a; self.pos.len()], 1.0, self.classifier.re_st);
        let (c, id): (_, Vec<u32>) = (self.cloud(), (0..self.pos.len() as u32).collect());
        (0..self.n_fluid)
            .map(|i| model.force(i, &self.all[i], &c, &id))
            .collect()
    }

    /// `Q / (2π a² γ_l)` of `forces` [γ_l l0] (one per liquid particle) for the spreading
    /// mode v = (x, y, −2 (z + ½)).
    pub fn spreading_work(&self, forces: &[Vec3]) -> f64 {
        let q: f64 = forces
            .iter()
            .zip(&self.pos)
            .map(|(f, p)| f.dot(&Vec3::new(p.x, p.y, -2.0 * (p.z + 0.5))))
            .sum();
        q / (2.0 * std::f64::consts::PI * self.base_radius.powi(2))
    }
}

/// γ_l = 1, γ_s and γ_sl (in units of water's γ_l) of the synthetic dispersive solid of
/// Young angle `young_deg` against water (docs/method.md §12, eq. 40).
pub fn synthetic_energies(young_deg: f64) -> Energies {
    let water = find("water")
        .expect("water is in the built-in library")
        .energy;
    let solid = synthetic_dispersive_solid(young_deg, &water);
    let gl = water.total();
    Energies {
        gamma_l: 1.0,
        gamma_s: solid.total() / gl,
        gamma_sl: gamma_sl(&solid, &water) / gl,
    }
}

/// What the static test reads of a `[wetting]` table: the classifier in l0 units (l0 = 1)
/// and `natsume`'s Heaviside width and eq. (37) direction (built by
/// [`super::WettingModel::cap_reading`]).
#[derive(Debug, Clone, Copy)]
pub struct Reading {
    /// Detection and classification, lengths in l0.
    pub classifier: Classifier,
    /// Dx of eq. (38).
    pub heaviside_width: f64,
    /// Eq. (37) on the targets along n^in (its first line).
    pub along_normal: bool,
}

/// Which model's forces [`preferred_angles`] evaluates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// The proposed model ([`CapOnPlate::natsume_forces`]).
    Natsume,
    /// The Kondo baseline ([`CapOnPlate::kondo_forces`]).
    Kondo,
    /// The surface-energy pair potential ([`CapOnPlate::adhesion_forces`]).
    Adhesion,
}

/// The preferred angle of `model` on each solid angle of `youngs` [deg] (for `kondo` the
/// prescribed angle), over caps of [`cap_angles`] with the volume of a hemisphere of
/// `radius` [l0]; `None` where Q keeps its sign over 20–160°.
pub fn preferred_angles(
    model: Model,
    youngs: &[f64],
    radius: f64,
    spec: &Reading,
) -> Vec<Option<f64>> {
    let caps: Vec<(f64, CapOnPlate)> = cap_angles()
        .into_iter()
        .map(|t| (t, CapOnPlate::new(t, radius, spec)))
        .collect();
    youngs
        .iter()
        .map(|&y| {
            let q: Vec<(f64, f64)> = caps
                .iter()
                .map(|(t, c)| {
                    let f = match model {
                        Model::Natsume => c.natsume_forces(spec, y),
                        Model::Kondo => c.kondo_forces(y),
                        Model::Adhesion => c.adhesion_forces(y),
                    };
                    (*t, c.spreading_work(&f))
                })
                .collect();
            preferred_angle(&q)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_caps_keep_the_drop_volume() {
        let volume = 2.0 / 3.0 * std::f64::consts::PI * 1000.0;
        for theta in [30.0, 90.0, 150.0] {
            let n = lattice_cap(theta, REFERENCE_RADIUS).len() as f64;
            assert!((n / volume - 1.0).abs() < 0.02, "{theta}: {n} particles");
        }
    }

    #[test]
    fn the_preferred_angle_is_the_stable_sign_change() {
        let q = |t: f64| exact_spreading_work(t, 70.0);
        let samples: Vec<(f64, f64)> = (2..=16)
            .map(|k| (10.0 * k as f64, q(10.0 * k as f64)))
            .collect();
        let found = preferred_angle(&samples).expect("a sign change");
        // 70° is a sample with Q = 0: the crossing is found exactly there.
        assert!((found - 70.0).abs() < 1e-9, "{found}");
        // Q > 0 everywhere (a solid that wets completely): no equilibrium.
        assert_eq!(preferred_angle(&[(20.0, 0.1), (30.0, 0.2)]), None);
    }
}
