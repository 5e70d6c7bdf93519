//! Kondo, Koshizuka & Takimoto (2007) inter-particle potential, eqs. (7)–(8), (L9)–(L10),
//! in the cohesive orientation of (I4), and the lattice constants of docs/method.md §11.1, §11.6 and §3
//! that turn surface free energies into potential coefficients.
//!
//! All sums run over a perfect cubic lattice of spacing l0 and are computed, not hard-coded.

use crate::particles::Vec3;
use serde::{Deserialize, Serialize};

/// Cohesive pair kernel (I4): `g(r) = −f^ip(r) = (r − l0)(r_e − r)` for r ≤ r_e, else 0.
/// Attractive (g > 0) for l0 < r < r_e, repulsive for r < l0.
#[inline]
pub fn g(r: f64, l0: f64, re: f64) -> f64 {
    if r <= re { (r - l0) * (re - r) } else { 0.0 }
}

/// Potential φ(r) of (L9), with dφ/dr = f^ip(r) = (r − l0)(r − r_e).
#[inline]
pub fn phi(r: f64, l0: f64, re: f64) -> f64 {
    if r <= re {
        (r - 1.5 * l0 + 0.5 * re) * (r - re) * (r - re) / 3.0
    } else {
        0.0
    }
}

/// Lattice points `l0·(i, j, k)` within `re` of the origin, self excluded, kept by `keep`.
pub(crate) fn lattice(l0: f64, re: f64, keep: impl Fn(i64, i64, i64) -> bool) -> Vec<Vec3> {
    let n = (re / l0).ceil() as i64 + 1;
    let mut out = Vec::new();
    for k in -n..=n {
        for j in -n..=n {
            for i in -n..=n {
                let p = Vec3::new(i as f64, j as f64, k as f64) * l0;
                if (i, j, k) != (0, 0, 0) && p.norm() <= re && keep(i, j, k) {
                    out.push(p);
                }
            }
        }
    }
    out
}

/// `Σ_j φ(r_ij)` over the full lattice neighbourhood of a particle [m³]: a bulk particle's
/// potential sum, the zero of the surface energy the potential implies.
pub fn bulk_phi_sum(l0: f64, re: f64) -> f64 {
    lattice(l0, re, |_, _, _| true)
        .iter()
        .map(|p| phi(p.norm(), l0, re))
        .sum()
}

/// `Σ_j g(r_ij) e_ij` for particle i at the origin over the given neighbour offsets.
pub fn cohesive_sum(offsets: &[Vec3], l0: f64, re: f64) -> Vec3 {
    offsets
        .iter()
        .map(|r| r / r.norm() * g(r.norm(), l0, re))
        .sum()
}

/// Constants of the potential on the cubic lattice for one radius (docs/method.md §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PotentialConstants {
    /// α0 = |Σ g e| of a surface particle of the flat half-space z ≤ 0 [m²] (|F^l|^flat / C^l).
    pub alpha0: f64,
    /// T_n of (I9) [dimensionless]: Σ g e·n^p over the half-space, per l0².
    pub t_n: f64,
    /// T_e of (I9): Σ g e·e^p over the half-space neighbours with x > 0, per l0².
    pub t_e: f64,
    /// Kondo's double sum Σ_{i in column A} Σ_{j in half-space B} φ(r_ij) [m³] of (L10).
    pub kondo_phi_sum: f64,
}

impl PotentialConstants {
    /// Lattice sums for spacing `l0` and potential radius `re` (docs/method.md §11.1: 3.1 l0).
    pub fn compute(l0: f64, re: f64) -> Self {
        let half = lattice(l0, re, |_, _, k| k <= 0);
        let s = cohesive_sum(&half, l0, re);
        let n_p = Vec3::new(0.0, 0.0, -1.0);
        let t_n = half
            .iter()
            .map(|r| g(r.norm(), l0, re) * (r / r.norm()).dot(&n_p))
            .sum::<f64>()
            / (l0 * l0);
        let t_e = half
            .iter()
            .filter(|r| r.x > 0.5 * l0)
            .map(|r| g(r.norm(), l0, re) * r.x / r.norm())
            .sum::<f64>()
            / (l0 * l0);
        // Column A: particles (0, 0, a) with a ≥ 1 above the plane; B: the half-space k ≤ 0.
        let reach = (re / l0).ceil() as i64 + 1;
        let mut kondo = 0.0;
        for a in 1..=reach {
            let col = Vec3::new(0.0, 0.0, a as f64 * l0);
            for k in -reach..=0 {
                for j in -reach..=reach {
                    for i in -reach..=reach {
                        let p = Vec3::new(i as f64, j as f64, k as f64) * l0;
                        kondo += phi((p - col).norm(), l0, re);
                    }
                }
            }
        }
        Self {
            alpha0: s.norm(),
            t_n,
            t_e,
            kondo_phi_sum: kondo,
        }
    }

    /// Kondo's liquid–liquid coefficient (L10): `C_ll = 2 γ_l l0² / Σ Σ φ` [N/m²], γ_l in N/m.
    pub fn kondo_c_ll(&self, gamma_l: f64, l0: f64) -> f64 {
        2.0 * gamma_l * l0 * l0 / self.kondo_phi_sum
    }

    /// Kondo's solid–liquid coefficient, eq. (6): `C_sl = (1 + cos θ)/2 · C_ll`.
    pub fn kondo_c_sl(c_ll: f64, theta_deg: f64) -> f64 {
        0.5 * (1.0 + theta_deg.to_radians().cos()) * c_ll
    }

    /// Proposed coefficient of eq. (41) under (I9): `C^k = γ_k / (l0 (T_n − T_e))` [N/m²].
    pub fn proposed_c(&self, gamma_k: f64, l0: f64) -> f64 {
        gamma_k / (l0 * (self.t_n - self.t_e))
    }

    /// |F^l| / α0 of a particle with `depth` liquid layers above it (docs/method.md §11.3).
    pub fn depth_ratio(&self, depth: i64, l0: f64, re: f64) -> f64 {
        let below = lattice(l0, re, |_, _, k| k <= depth);
        cohesive_sum(&below, l0, re).norm() / self.alpha0
    }
}

/// `[wetting] model = "kondo"`: its keys (lengths in l0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct KondoParams {
    /// Prescribed contact angle [degrees] of eq. (6); default: the solid's Young angle.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_angle_deg: Option<f64>,
    /// Potential radius r_e^st [l0] (3.1); at most the largest neighbour radius.
    pub re_st: f64,
}

impl Default for KondoParams {
    fn default() -> Self {
        Self {
            contact_angle_deg: None,
            re_st: 3.1,
        }
    }
}

impl KondoParams {
    /// The angle eq. (6) prescribes: `contact_angle_deg`, else the solid's Young angle.
    pub fn angle_deg(&self, young_deg: Option<f64>) -> Option<f64> {
        self.contact_angle_deg.or(young_deg)
    }

    /// Value checks against the largest list radius `r_max` [l0].
    pub fn check(&self, r_max: f64) -> Result<(), (String, String)> {
        if let Some(t) = self.contact_angle_deg
            && !(t > 0.0 && t < 180.0)
        {
            return Err((
                "contact_angle_deg".into(),
                format!("must be in (0, 180) degrees, got {t}"),
            ));
        }
        super::check_radius("re_st", self.re_st, r_max)
    }

    /// The model for the resolved energies (90° when no angle is known; the scenario
    /// refuses that case before building).
    pub fn build(&self, w: &super::WettingInputs) -> KondoForce {
        let angle = self.angle_deg(w.young_deg).unwrap_or(90.0);
        KondoForce::new(w.gamma_l, angle, w.l0, self.re_st * w.l0)
    }
}

/// Kondo's potential-force surface tension with a prescribed contact angle, docs/method.md §11.2
/// (the paper's baseline): on every liquid particle
/// `F_i = C_ll Σ_{liquid j} g e_ij + C_sl Σ_{solid j} g e_ij` (eqs. 6–8 with (I4)), in N; the
/// acceleration is `F_i / (ρ l0³)`.
#[derive(Debug, Clone, Copy)]
pub struct KondoForce {
    /// Liquid–liquid coefficient C_ll [N/m²] (L10).
    pub c_ll: f64,
    /// Solid–liquid coefficient C_sl [N/m²] (eq. 6).
    pub c_sl: f64,
    /// Particle spacing [m].
    pub l0: f64,
    /// Potential radius r_e^st [m].
    pub re: f64,
}

impl KondoForce {
    /// Coefficients for surface tension `gamma_l` [N/m] and prescribed angle `theta_deg`.
    pub fn new(gamma_l: f64, theta_deg: f64, l0: f64, re: f64) -> Self {
        let c = PotentialConstants::compute(l0, re);
        let c_ll = c.kondo_c_ll(gamma_l, l0);
        Self {
            c_ll,
            c_sl: PotentialConstants::kondo_c_sl(c_ll, theta_deg),
            l0,
            re,
        }
    }

    /// Force [N] on liquid particle i from its neighbours `nbrs` (any kind).
    pub fn force(&self, i: usize, nbrs: &[u32], c: &crate::operators::Cloud) -> Vec3 {
        let liquid = |j: usize| c.kind[j] == crate::particles::Kind::Fluid;
        pair_force(i, nbrs, c.pos, self.l0, self.re, |j| {
            if liquid(j) { self.c_ll } else { self.c_sl }
        })
    }
}

/// `Σ_j C_j g(r_ij) e_ij` [N] on particle i over `nbrs` (eqs. 7–8 with (I4)), with the
/// coefficient `coefficient(j)` [N/m²] of each pair.
pub fn pair_force(
    i: usize,
    nbrs: &[u32],
    pos: &[Vec3],
    l0: f64,
    re: f64,
    coefficient: impl Fn(usize) -> f64,
) -> Vec3 {
    let mut f = Vec3::zeros();
    for &j in nbrs {
        let j = j as usize;
        let r = pos[j] - pos[i];
        let d = r.norm();
        f += r * (coefficient(j) * g(d, l0, re) / d);
    }
    f
}

impl crate::models::SurfaceForce for KondoForce {
    fn accumulate(
        &self,
        ctx: &crate::models::SurfaceContext,
        acc: &mut [Vec3],
    ) -> crate::models::SurfaceReport {
        use rayon::prelude::*;
        let mass = ctx.rho * self.l0.powi(3);
        acc[..ctx.n_fluid]
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, a)| *a += self.force(i, ctx.nl.all(i), &ctx.cloud) / mass);
        crate::models::SurfaceReport::default()
    }
}
