//! `adhesion`, a wetting model driven by surface energies: a pair potential of Kondo, Koshizuka &
//! Takimoto's (2007) form (eqs. 7–8, (L9)–(L10), docs/method.md §5.2) whose coefficients come
//! from the works of cohesion and adhesion instead of a prescribed angle.
//!
//! - Kernel: `g(r) = (r − a)(r_e − r)`, Kondo's parabola with its zero moved from l0 to the
//!   radius `a` at which the lattice's bulk virial Σ g(r) r vanishes ([`zero_virial_root`],
//!   2.06 l0 for r_e = 3.1 l0). Kondo's own kernel leaves a bulk virial that the pressure
//!   must carry (1.7 kPa in a water drop at l0 = 0.1 mm, twelve times its Laplace pressure);
//!   on the consistent core the Kondo-kernel drop's end angle depends on its start (a 30°
//!   drop from 20° to 41°, docs/wetting.md). With this kernel the same glass drop ends at
//!   55.5° from the hemisphere and 54.8° from a 15° cap; a free R = 10 l0 drop shows 343 Pa
//!   in its core against 2γ/R = 146 Pa (the disordered liquid's virial is not the lattice's).
//! - Liquid–liquid: `C_ll = 2 γ_l l0² / Σ Σ φ` (L10): separating two liquid half-spaces
//!   costs the work of cohesion 2 γ_l per area.
//! - Liquid–solid: `C_ls(j) = C_ll W_a(j) / (2 γ_l)` for the material of solid particle j,
//!   with the work of adhesion `W_a = γ_l + γ_s − γ_sl` of the paper's eq. (28) and γ_sl from
//!   the Kitazaki–Hata components of liquid and solid (eq. 40,
//!   `crate::models::kitazaki_hata1972`): a liquid on the solid costs γ_l − W_a per wetted
//!   area. With Young's law (W_a = γ_l (1 + cos θ_Y)) this is Kondo's eq. (6); but nothing
//!   reads an angle, nothing is calibrated, and a plate of two materials gives each particle
//!   its own coefficient. A calibration K that sharpens the contrast
//!   (`C_ls/C_ll = ½ + (W_a − γ_l)/(2 K γ_l)`, K = 0.683 from the coarse glass and paraffin
//!   drops) was measured and dropped: below K = 1 a solid of θ_Y < acos K attracts the liquid
//!   more than the liquid itself does, and the drop on glass came apart into a film
//!   (docs/wetting.md).
//!
//! The model is a sum of pair potentials `U_ij = −C_ij φ(r_ij)`, so
//! - it implies an energy ([`AdhesionForce::energy`]) that the forces only spend;
//! - each pair force acts on both particles with opposite signs (Newton's third law): the
//!   solid's share is [`AdhesionForce::solid_reaction`].

use super::kondo2007;
use crate::models::{SurfaceContext, SurfaceForce, SurfaceReport};
use crate::operators::Cloud;
use crate::particles::{Kind, Vec3};
use rayon::prelude::*;

/// Lattice points `l0·(i, j, k)` within `re` of the origin (self excluded), as distances.
fn lattice_distances(l0: f64, re: f64) -> Vec<f64> {
    let n = (re / l0).ceil() as i64 + 1;
    let mut out = Vec::new();
    for k in -n..=n {
        for j in -n..=n {
            for i in -n..=n {
                let r = ((i * i + j * j + k * k) as f64).sqrt() * l0;
                if r > 0.0 && r <= re {
                    out.push(r);
                }
            }
        }
    }
    out
}

/// The zero `a` of the kernel at which the bulk virial `Σ (r − a)(r_e − r) r` of the cubic
/// lattice vanishes [m].
pub fn zero_virial_root(l0: f64, re: f64) -> f64 {
    let r = lattice_distances(l0, re);
    let num: f64 = r.iter().map(|r| r * r * (re - r)).sum();
    let den: f64 = r.iter().map(|r| r * (re - r)).sum();
    num / den
}

/// Kernel `g(r) = (r − a)(r_e − r)` for r ≤ r_e, else 0 (attractive where positive):
/// Kondo's kernel with its zero at `a`.
#[inline]
pub fn g(r: f64, a: f64, re: f64) -> f64 {
    kondo2007::g(r, a, re)
}

/// Potential φ with dφ/dr = −g and φ(r_e) = 0 (Kondo's (L9) with its zero at `a`).
#[inline]
pub fn phi(r: f64, a: f64, re: f64) -> f64 {
    kondo2007::phi(r, a, re)
}

/// Kondo's double sum (L10) for this kernel: Σ over a column above a plane of Σ φ over the
/// lattice half-space below it [m³].
fn half_space_sum(l0: f64, a: f64, re: f64) -> f64 {
    let reach = (re / l0).ceil() as i64 + 1;
    let mut s = 0.0;
    for h in 1..=reach {
        for k in -reach..=0 {
            for j in -reach..=reach {
                for i in -reach..=reach {
                    let d = Vec3::new(i as f64, j as f64, (k - h) as f64) * l0;
                    s += phi(d.norm(), a, re);
                }
            }
        }
    }
    s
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
    /// The kernel's zero a [m] ([`zero_virial_root`]).
    pub a: f64,
    /// Particle spacing [m].
    pub l0: f64,
    /// Potential radius r_e^st [m].
    pub re: f64,
}

impl AdhesionForce {
    /// The model for liquid surface tension `gamma_l` [N/m] and the work of adhesion
    /// `w_a_by_id[id]` [N/m] of every particle (liquid entries are ignored).
    pub fn new(gamma_l: f64, w_a_by_id: &[f64], l0: f64, re: f64) -> Self {
        let a = zero_virial_root(l0, re);
        let c_ll = 2.0 * gamma_l * l0 * l0 / half_space_sum(l0, a, re);
        let phi_bulk = lattice_distances(l0, re)
            .iter()
            .map(|&r| phi(r, a, re))
            .sum();
        // C_ls / C_ll = W_a / (2 γ_l): at most 1 on a partially wetting solid.
        let ratio = |w: f64| w / (2.0 * gamma_l);
        Self {
            c_ll,
            c_by_id: w_a_by_id.iter().map(|&w| c_ll * ratio(w)).collect(),
            phi_bulk,
            a,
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
        let mut f = Vec3::zeros();
        for &j in nbrs {
            let j = j as usize;
            let r = c.pos[j] - c.pos[i];
            let d = r.norm();
            f += r * (self.coefficient(j, c, id) * g(d, self.a, self.re) / d);
        }
        f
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
                    let p = phi((c.pos[j] - c.pos[i]).norm(), self.a, self.re);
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
                        (j, -r * (k * g(d, self.a, self.re) / d))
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
    fn name(&self) -> &'static str {
        "adhesion"
    }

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
