//! The proposed wettability model of Natsume, Oishi, Oshima & Mukai (the paper this repository
//! implements; about 2021–22), model name `natsume`: adhesional wetting (eqs. 28–32),
//! spreading wetting (33–35), the approximate Heaviside on α/α0 (38–39, I8), their
//! combination (36), inserted into the Ishii–Sugii force (37). docs/method.md §11, §4 step 2.
//!
//! Readings (register codes, looked up in docs/method.md §16): A1/I4 cohesive orientation; A9 F^l over liquid neighbours,
//! F^s and F^sl over solid neighbours; A10 wall normal by (I7); A11 r_wn = 3.1 l0; A12
//! V-pred pinning with its own radius r_pin; A13/A14 x = α/α0 − Dx/2, H = 0 for α ≥ Dx α0;
//! A15/A16 eq. (37) as in [`super::ishii_sugii2012`]; A17 C^k = γ_k/(l0 (T_n − T_e)) (I9).
//! Eq. (37) multiplies the target's vector F_i of eq. (36) (its second line, docs/method.md §11.5);
//! `eq37_direction = "normal"` switches to its first line, along n^in with F_i · n^in
//! (docs/natsume.md: it settles every drop of the sweep and gets 70–140° right, but
//! hydrophilic drops do not spread).
//! The optional calibration factor k_cal of docs/method.md §11.6 multiplies every C^k; it is measured
//! once on the reference lattice sphere by [`calibration_factor`], never per scenario, and
//! multiplied by the relaxed-drop factor of `nureru::calibrate`.

use super::classify::{Classifier, Local, WetClass, brute_force_lists};
use super::ishii_sugii2012;
use super::kondo2007::PotentialConstants;
use crate::kernel::LatticeConstants;
use crate::models::{SurfaceContext, SurfaceForce, SurfaceReport};
use crate::operators::Cloud;
use crate::particles::{Kind, Vec3};
use serde::{Deserialize, Serialize};

/// Approximate Heaviside of eq. (38) on x = α/α0 − Dx/2 (I8): 1 below −Dx/2, 0 above Dx/2.
pub fn heaviside(alpha_ratio: f64, dx: f64) -> f64 {
    let x = alpha_ratio - 0.5 * dx;
    if x < -0.5 * dx {
        1.0
    } else if x > 0.5 * dx {
        0.0
    } else {
        1.0 - 0.5
            * ((2.0 * x + dx) / dx
                + (2.0 * std::f64::consts::PI * x / dx).sin() / std::f64::consts::PI)
    }
}

/// Eqs. (30), (32), (35) and (36): `F = F^an − H F^e` from the potential forces
/// `[F^s, F^l, F^sl]` [N], the unit wall normal and the Heaviside value `h`. With `project`
/// (the paper) F^an is F^a's wall-normal part; without it the whole F^a (a reading
/// `experiments/cap_work.rs` tries).
pub fn combine([f_s, f_l, f_sl]: [Vec3; 3], n_wall: &Vec3, h: f64, project: bool) -> Vec3 {
    let f_a = f_s + f_l - f_sl; // eq. (30)
    let f_an = if project {
        n_wall * f_a.dot(n_wall) // eq. (32)
    } else {
        f_a
    };
    let f_e = f_s - f_l - f_sl; // eq. (35)
    f_an - f_e * h // eq. (36)
}

/// Eq. (37)'s first line on a target: the part of its force `f` along the unit normal
/// `n_in`, `(f · n^in) n^in` (`[wetting] eq37_direction = "normal"`).
pub fn along_normal_part(f: Vec3, n_in: &Vec3) -> Vec3 {
    n_in * f.dot(n_in)
}

/// `wetting.eq37_direction`: the direction of eq. (37)'s force on the wetting targets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Eq37Direction {
    /// Along F_i of eq. (36): the second line of eq. (37) read literally (the default).
    Force,
    /// Along n^in with the normal part F_i · n^in: the first line.
    Normal,
}

/// `[wetting] model = "natsume"`: its keys (lengths in l0; defaults from docs/method.md §4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NatsumeParams {
    /// Potential radius r_e^st [l0] (3.1); at most the largest neighbour radius.
    pub re_st: f64,
    /// η of eq. (23) (0.2).
    pub eta: f64,
    /// β1 of the eigenvalue test (0.2).
    pub beta1: f64,
    /// β2 of the eigenvalue test (0.8).
    pub beta2: f64,
    /// Marrone scan radius h [l0] (1.05).
    pub marrone_h: f64,
    /// Wall-neighbour radius r_wn [l0] (3.1, docs/method.md §11.3).
    pub r_wn: f64,
    /// Inner particles within r_pin [l0] of a solid move with the wall (V-pred,
    /// docs/method.md §11.3); 0 switches pinning off.
    pub r_pin: f64,
    /// Width Dx of the Heaviside of eq. (38) (0.75, I8).
    pub heaviside_width: f64,
    /// Multiply every C^k by the calibration factor k_cal of docs/method.md §11.6 so that a free
    /// drop shows the physical Laplace pressure (false: the paper's literal scale).
    pub calibrate: bool,
    /// With `calibrate`: the relaxed-drop factor of docs/method.md §11.6 on top of the lattice-sphere
    /// k_cal (the part of the surface force the MPS projection does not turn into pressure;
    /// measured by `nureru calibrate`, default [`RELAXED_FACTOR`]; 1 = the static
    /// lattice-sphere calibration only).
    pub calibration_relaxed: f64,
    /// Direction of eq. (37)'s force on the wetting targets: `force` (along F_i of eq. 36,
    /// the second line of eq. 37 read literally, the default) or `normal` (along n^in with
    /// the normal part F_i · n^in, the first line: `d (P^n − P^n|flat) / h n^in`, P^n the
    /// force in the normal direction). Outer particles are the same either way (F^l is
    /// along n^in).
    pub eq37_direction: Eq37Direction,
}

impl Default for NatsumeParams {
    fn default() -> Self {
        Self {
            re_st: 3.1,
            eta: 0.2,
            beta1: 0.2,
            beta2: 0.8,
            marrone_h: 1.05,
            r_wn: 3.1,
            r_pin: 3.1,
            heaviside_width: 0.75,
            calibrate: true,
            calibration_relaxed: RELAXED_FACTOR,
            eq37_direction: Eq37Direction::Force,
        }
    }
}

impl NatsumeParams {
    /// The classifier for spacing `l0` (lengths from l0 units to metres), with α0 computed
    /// on the lattice.
    pub fn classifier(&self, l0: f64) -> Classifier {
        Classifier {
            l0,
            re_st: self.re_st * l0,
            alpha0: PotentialConstants::compute(l0, self.re_st * l0).alpha0,
            eta: self.eta,
            beta1: self.beta1,
            beta2: self.beta2,
            marrone_h: self.marrone_h * l0,
            r_wn: self.r_wn * l0,
            r_pin: self.r_pin * l0,
        }
    }

    /// What the static virtual-work test reads of these parameters (lengths in l0).
    pub fn cap_reading(&self) -> super::virtual_work::Reading {
        super::virtual_work::Reading {
            classifier: self.classifier(1.0),
            heaviside_width: self.heaviside_width,
            along_normal: self.eq37_direction == Eq37Direction::Normal,
        }
    }

    /// Value checks against the largest list radius `r_max` [l0]; errors name the key.
    pub fn check(&self, r_max: f64) -> Result<(), (String, String)> {
        let c = self.calibration_relaxed;
        if !(c.is_finite() && (0.2..=5.0).contains(&c)) {
            return Err((
                "calibration_relaxed".into(),
                format!(
                    "must be a factor in [0.2, 5] (1 = lattice-sphere calibration only), got {c}"
                ),
            ));
        }
        super::check_radius("re_st", self.re_st, r_max)?;
        super::check_radius("r_wn", self.r_wn, r_max)?;
        if !(self.r_pin >= 0.0 && self.r_pin <= r_max) {
            return Err((
                "r_pin".into(),
                format!(
                    "must be in [0, {r_max}] l0 (0 = no pinning), got {}",
                    self.r_pin
                ),
            ));
        }
        for (key, v) in [
            ("eta", self.eta),
            ("beta1", self.beta1),
            ("beta2", self.beta2),
        ] {
            if !(v > 0.0 && v < 1.0) {
                return Err((key.into(), format!("must be in (0, 1), got {v}")));
            }
        }
        if self.beta1 >= self.beta2 {
            return Err((
                "beta2".into(),
                format!("must exceed beta1 = {}, got {}", self.beta1, self.beta2),
            ));
        }
        for (key, v) in [
            ("marrone_h", self.marrone_h),
            ("heaviside_width", self.heaviside_width),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err((key.into(), format!("must be > 0, got {v}")));
            }
        }
        Ok(())
    }

    /// The model for spacing `w.l0` and the `[wetting]` solid's energies.
    pub fn build(&self, w: &super::WettingInputs) -> NatsumeForce {
        let energies = Energies {
            gamma_l: w.gamma_l,
            gamma_s: w.gamma_s,
            gamma_sl: w.gamma_sl,
        };
        NatsumeForce::new(
            self.classifier(w.l0),
            energies,
            self.calibrate.then_some(self.calibration_relaxed),
            self.heaviside_width,
        )
        .along_normal(self.eq37_direction == Eq37Direction::Normal)
    }
}

/// Surface free energies the model needs [N/m].
#[derive(Debug, Clone, Copy)]
pub struct Energies {
    /// γ_l of the liquid.
    pub gamma_l: f64,
    /// γ_s of the solid.
    pub gamma_s: f64,
    /// γ_sl of the interface, eq. (40).
    pub gamma_sl: f64,
}

/// The `natsume` surface force.
#[derive(Debug, Clone, Copy)]
pub struct NatsumeForce {
    /// Detection and classification parameters.
    pub classifier: Classifier,
    /// Surface free energies.
    pub energies: Energies,
    /// K = k_cal / (l0 (T_n − T_e)) [1/m], so that C^k = K γ_k (eq. 41 with I9).
    pub k: f64,
    /// Calibration factor applied (1 = the paper's literal scale).
    pub k_cal: f64,
    /// Dx of eq. (38) (0.75).
    pub heaviside_width: f64,
    /// Eq. (37)'s force on the targets along n^in with F_i · n^in (its first line) instead
    /// of along F_i (`[wetting] eq37_direction = "normal"`).
    pub along_normal: bool,
}

impl NatsumeForce {
    /// Model for spacing `l0` with the given classifier (its α0 is recomputed on the lattice).
    pub fn new(
        mut classifier: Classifier,
        energies: Energies,
        calibrate: Option<f64>,
        dx: f64,
    ) -> Self {
        let l0 = classifier.l0;
        let pc = PotentialConstants::compute(l0, classifier.re_st);
        classifier.alpha0 = pc.alpha0;
        // docs/method.md §11.6: the lattice-sphere factor, times the relaxed-drop factor
        // (`nureru::calibrate`) when calibration is on.
        let k_cal = calibrate.map_or(1.0, |relaxed| relaxed * calibration_factor(&classifier));
        Self {
            classifier,
            energies,
            k: k_cal / (l0 * (pc.t_n - pc.t_e)),
            k_cal,
            heaviside_width: dx,
            along_normal: false,
        }
    }

    /// The same model with eq. (37) on the targets along n^in (`along`) or along F_i.
    pub fn along_normal(self, along: bool) -> Self {
        Self {
            along_normal: along,
            ..self
        }
    }

    /// F_i of a wetting-target particle, eq. (36): `F^an − H F^e` [N].
    pub fn target_force(&self, loc: &Local) -> Vec3 {
        let e = &self.energies;
        let f_s = loc.s_w * (self.k * e.gamma_s); // eq. (31), k = s
        let f_sl = loc.s_w * (self.k * e.gamma_sl); // eq. (31), k = sl
        let f_l = loc.s_l * (self.k * e.gamma_l); // eq. (31), k = l
        let h = heaviside(
            loc.alpha_ratio(self.classifier.alpha0),
            self.heaviside_width,
        );
        let f = combine([f_s, f_l, f_sl], &loc.n_wall, h, true);
        if self.along_normal {
            along_normal_part(f, &loc.n_in())
        } else {
            f
        }
    }

    /// F_i that enters eq. (37): eq. (36) for targets, F^l for outer particles, else none.
    pub fn potential_force(&self, loc: &Local) -> Option<Vec3> {
        match loc.class {
            WetClass::Target => Some(self.target_force(loc)),
            WetClass::Outer => Some(loc.s_l * (self.k * self.energies.gamma_l)),
            _ => None,
        }
    }

    /// F^surf_i [N/m³] of every liquid particle from the classification `locals`, and the
    /// number of clamped particles.
    pub fn surface_forces<'a>(
        &self,
        locals: &[Local],
        all: impl Fn(usize) -> &'a [u32] + Sync,
        c: &Cloud,
    ) -> (Vec<Vec3>, usize) {
        ishii_sugii2012::forces(
            locals,
            |i| locals[i].n_in(),
            |i| self.potential_force(&locals[i]),
            all,
            c,
            (self.classifier.l0, self.classifier.re_st),
        )
    }
}

impl SurfaceForce for NatsumeForce {
    fn accumulate(&self, ctx: &SurfaceContext, acc: &mut [Vec3]) -> SurfaceReport {
        let (nl, nf) = (ctx.nl, ctx.n_fluid);
        let locals = self.classifier.classify_all(
            nf,
            |i| nl.all(i),
            |i| nl.near(i),
            &ctx.cloud,
            &ctx.radii.grad,
        );
        let (f, clamped) = self.surface_forces(&locals, |i| nl.all(i), &ctx.cloud);
        for (a, f) in acc.iter_mut().zip(&f) {
            *a += f / ctx.rho;
        }
        SurfaceReport {
            class: locals.iter().map(|l| l.class).collect(),
            alpha_ratio: locals
                .iter()
                .map(|l| l.alpha_ratio(self.classifier.alpha0))
                .collect(),
            pinned: locals.iter().map(|l| l.pinned).collect(),
            clamped,
            accel: Vec::new(),
        }
    }
}

/// `calibration_relaxed` measured by `nureru calibrate` (`nureru::calibrate`; 2,000 steps,
/// mean over steps 500–2,000) at l0 = 0.1 mm, dt = 0.01 ms and the default `[pressure]` and
/// `[wetting]` keys. It multiplies the lattice-sphere k_cal (docs/method.md §11.6).
pub const RELAXED_FACTOR: f64 = 1.79;

/// Radius of the reference lattice sphere of docs/method.md §11.6, in l0.
pub const REFERENCE_SPHERE_RADIUS: f64 = 10.0;

/// k_cal = 2γ_l / (R p_eff) on the reference lattice sphere (lattice points with |x| < 10 l0,
/// no wall, static), with `p_eff = Σ_surface (F^surf_i · n^in_i) V0 / (4π R²)` and R the
/// volume-equivalent radius (docs/method.md §11.5, §11.6). A pure lattice number: it does not depend
/// on l0 or γ_l, only on the detection parameters.
pub fn calibration_factor(classifier: &Classifier) -> f64 {
    let mut cl = *classifier;
    let l0 = 1.0;
    let scale = 1.0 / classifier.l0;
    cl.l0 = l0;
    cl.re_st *= scale;
    cl.marrone_h *= scale;
    cl.r_wn *= scale;
    cl.r_pin *= scale;
    cl.alpha0 = PotentialConstants::compute(l0, cl.re_st).alpha0;
    let n = REFERENCE_SPHERE_RADIUS as i64;
    let mut pos = Vec::new();
    for k in -n..=n {
        for j in -n..=n {
            for i in -n..=n {
                let p = Vec3::new(i as f64, j as f64, k as f64);
                if p.norm() < REFERENCE_SPHERE_RADIUS {
                    pos.push(p);
                }
            }
        }
    }
    let (f, locals) = static_liquid_forces(&pos, &cl);
    let r_eq = (3.0 * pos.len() as f64 / (4.0 * std::f64::consts::PI)).cbrt();
    let push: f64 = (0..pos.len())
        .filter(|&i| locals[i].class.is_surface())
        .map(|i| f[i].dot(&locals[i].n_in()))
        .sum();
    let p_eff = push / (4.0 * std::f64::consts::PI * r_eq * r_eq);
    2.0 / (r_eq * p_eff)
}

/// Eq. (37)'s force on a static cloud of liquid points `pos` (no solid, spacing
/// `classifier.l0`, lists by brute force) with γ_l = 1 and no calibration (k_cal = 1), and
/// the classification it came from: what [`calibration_factor`] measures on the lattice
/// sphere, and what `experiments/ellipsoid.rs` looks at on spheroids.
pub fn static_liquid_forces(pos: &[Vec3], classifier: &Classifier) -> (Vec<Vec3>, Vec<Local>) {
    let cl = *classifier;
    let l0 = cl.l0;
    let kind = vec![Kind::Fluid; pos.len()];
    let c = Cloud { pos, kind: &kind };
    let grad = LatticeConstants::compute(l0, 2.1 * l0);
    let lists = |re: f64| brute_force_lists(pos, pos.len(), re);
    let (all, near) = (lists(cl.re_st.max(3.1 * l0)), lists(2.1 * l0));
    let locals = cl.classify_all(pos.len(), |i| &all[i], |i| &near[i], &c, &grad);
    let pc = PotentialConstants::compute(l0, cl.re_st);
    let model = NatsumeForce {
        classifier: cl,
        energies: Energies {
            gamma_l: 1.0,
            gamma_s: 0.0,
            gamma_sl: 0.0,
        },
        k: 1.0 / (l0 * (pc.t_n - pc.t_e)),
        k_cal: 1.0,
        heaviside_width: 0.75,
        along_normal: false,
    };
    let (f, _) = model.surface_forces(&locals, |i| &all[i], &c);
    (f, locals)
}
