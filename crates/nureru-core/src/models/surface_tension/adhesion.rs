//! `adhesion`, a wetting model driven by surface energies: Kondo, Koshizuka & Takimoto's
//! (2007) inter-particle potential (eqs. 7–8, (L9)–(L10), docs/method.md §11.2) whose
//! liquid–solid coefficient comes, particle by particle, from the work of adhesion of the
//! particle's own material instead of a prescribed angle.
//!
//! - Liquid–liquid: `C_ll = 2 γ_l l0² / Σ Σ φ` (L10): separating two liquid half-spaces
//!   costs the work of cohesion 2 γ_l per area.
//! - Liquid–solid: `C_ls(j) = C_ll W_a(j) / (2 γ_l)` for solid particle j, with the work of
//!   adhesion `W_a = γ_l + γ_s − γ_sl` of the paper's eq. (28) and γ_sl from the
//!   Kitazaki–Hata components of liquid and solid (eq. 40,
//!   `crate::models::kitazaki_hata1972`): a liquid on the solid costs γ_l − W_a per wetted
//!   area. With Young's law (W_a = γ_l (1 + cos θ_Y)) this is Kondo's eq. (6); but nothing
//!   reads an angle, nothing is calibrated, and a plate of two materials gives each particle
//!   its own coefficient.
//!
//! The model is a sum of pair potentials `U_ij = −C_ij φ(r_ij)`, so
//! - it implies an energy ([`AdhesionForce::energy`]) that the forces only spend;
//! - each pair force acts on both particles with opposite signs (Newton's third law): the
//!   solid's share is [`AdhesionForce::solid_reaction`].
//!
//! Two variants were measured and not kept (docs/wetting.md): a kernel whose zero sits where
//! the lattice's bulk virial vanishes (2.06 l0; it binds a lone particle on a hydrophilic
//! wall more than the bulk binds it, and 40 % of a glass drop left it as single particles
//! on the plate), and a contrast calibration K (below K = 1 a hydrophilic solid out-binds the
//! liquid itself).

use super::kondo2007::{PotentialConstants, bulk_phi_sum, g, pair_force, phi};
use crate::models::{SurfaceContext, SurfaceForce, SurfaceReport};
use crate::operators::Cloud;
use crate::particles::{Kind, Vec3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// `[wetting] model = "adhesion"`: its keys (lengths in l0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AdhesionParams {
    /// Potential radius r_e^st [l0] (3.1); at most the largest neighbour radius.
    pub re_st: f64,
}

impl Default for AdhesionParams {
    fn default() -> Self {
        Self { re_st: 3.1 }
    }
}

impl AdhesionParams {
    /// Value checks against the largest list radius `r_max` [l0].
    pub fn check(&self, r_max: f64) -> Result<(), (String, String)> {
        super::check_radius("re_st", self.re_st, r_max)
    }

    /// The model for the resolved energies (W_a of every particle by id).
    pub fn build(&self, w: &super::WettingInputs) -> AdhesionForce {
        AdhesionForce::new(w.gamma_l, &w.w_a_by_id, w.l0, self.re_st * w.l0)
    }
}

/// The pair-potential wetting model with one coefficient per solid particle.
#[derive(Debug, Clone)]
pub struct AdhesionForce {
    /// Liquid–liquid coefficient C_ll [N/m²] (L10).
    pub c_ll: f64,
    /// Liquid–solid coefficient of each particle by persistent id [N/m²] (liquid entries:
    /// C_ll, never read).
    c_by_id: Vec<f64>,
    /// Σ φ over the full lattice neighbourhood [m³]: a bulk particle's potential sum.
    phi_bulk: f64,
    /// Particle spacing [m].
    pub l0: f64,
    /// Potential radius r_e^st [m].
    pub re: f64,
}

impl AdhesionForce {
    /// The model for liquid surface tension `gamma_l` [N/m] and the work of adhesion
    /// `w_a_by_id[id]` [N/m] of every particle (liquid entries are ignored).
    pub fn new(gamma_l: f64, w_a_by_id: &[f64], l0: f64, re: f64) -> Self {
        let c_ll = PotentialConstants::compute(l0, re).kondo_c_ll(gamma_l, l0);
        let phi_bulk = bulk_phi_sum(l0, re);
        Self {
            c_ll,
            // C_ls / C_ll = W_a / (2 γ_l): at most 1 on a partially wetting solid.
            c_by_id: w_a_by_id
                .iter()
                .map(|&w| c_ll * w / (2.0 * gamma_l))
                .collect(),
            phi_bulk,
            l0,
            re,
        }
    }

    /// C of the pair (liquid particle, particle j).
    #[inline]
    fn coefficient(&self, j: usize, c: &Cloud, id: &[u32]) -> f64 {
        if c.kind[j] == Kind::Fluid {
            self.c_ll
        } else {
            self.c_by_id[id[j] as usize]
        }
    }

    /// Force [N] on liquid particle i from its neighbours `nbrs` (any kind).
    pub fn force(&self, i: usize, nbrs: &[u32], c: &Cloud, id: &[u32]) -> Vec3 {
        pair_force(i, nbrs, c.pos, self.l0, self.re, |j| {
            self.coefficient(j, c, id)
        })
    }

    /// The surface energy the potential implies [J], relative to the same particles in the
    /// bulk: `Σ_i ½ C_ll Φ_b − Σ_{liquid pairs} C_ll φ − Σ_{liquid–solid pairs} C_ls φ`, with
    /// Φ_b the lattice's Σ φ. A liquid half-space gives γ_l per area of its face, a liquid on
    /// a solid γ_l − W_a per wetted area.
    pub fn energy(&self, ctx: &SurfaceContext) -> f64 {
        let c = &ctx.cloud;
        let per: Vec<f64> = (0..ctx.n_fluid)
            .into_par_iter()
            .map(|i| {
                let mut e = 0.5 * self.c_ll * self.phi_bulk;
                // Before the first neighbour search there are no lists: no pair counts.
                let nbrs = if i < ctx.nl.len() { ctx.nl.all(i) } else { &[] };
                for &j in nbrs {
                    let j = j as usize;
                    let p = phi((c.pos[j] - c.pos[i]).norm(), self.l0, self.re);
                    let k = self.coefficient(j, c, ctx.id);
                    // A liquid pair is seen from both ends.
                    let share = if c.kind[j] == Kind::Fluid { 0.5 } else { 1.0 };
                    e -= share * k * p;
                }
                e
            })
            .collect();
        crate::reduce::sum(per.len(), |i| per[i])
    }

    /// The force [N] the liquid exerts on each particle through the potential (zero on
    /// liquid particles): the negative of the solid's share of every liquid–solid pair force.
    pub fn solid_reaction(&self, ctx: &SurfaceContext) -> Vec<Vec3> {
        let c = &ctx.cloud;
        let pairs: Vec<Vec<(u32, Vec3)>> = (0..ctx.n_fluid)
            .into_par_iter()
            .filter(|&i| i < ctx.nl.len())
            .map(|i| {
                ctx.nl
                    .all(i)
                    .iter()
                    .filter(|&&j| c.kind[j as usize].is_solid())
                    .map(|&j| {
                        let r = c.pos[j as usize] - c.pos[i];
                        let d = r.norm();
                        let k = self.coefficient(j as usize, c, ctx.id);
                        (j, -r * (k * g(d, self.l0, self.re) / d))
                    })
                    .collect()
            })
            .collect();
        let mut out = vec![Vec3::zeros(); c.pos.len()];
        for (j, f) in pairs.into_iter().flatten() {
            out[j as usize] += f;
        }
        out
    }
}

impl SurfaceForce for AdhesionForce {
    fn accumulate(&self, ctx: &SurfaceContext, acc: &mut [Vec3]) -> SurfaceReport {
        let mass = ctx.rho * self.l0.powi(3);
        acc[..ctx.n_fluid]
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, a)| *a += self.force(i, ctx.nl.all(i), &ctx.cloud, ctx.id) / mass);
        SurfaceReport::default()
    }

    fn energy(&self, ctx: &SurfaceContext) -> Option<f64> {
        Some(AdhesionForce::energy(self, ctx))
    }

    fn solid_reaction(&self, ctx: &SurfaceContext) -> Option<Vec<Vec3>> {
        Some(AdhesionForce::solid_reaction(self, ctx))
    }
}
