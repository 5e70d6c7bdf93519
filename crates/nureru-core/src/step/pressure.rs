//! Steps 4–6 of docs/method.md §4 with the Laplacian pressure equation (the default core): the
//! Dirichlet flags at r* (§7), the Tanaka–Masunaga PPE rows and their solve (§6), and the
//! pressure correction (§8). The consistent projection of §9
//! (`pressure.gradient_form = "consistent"`) replaces steps 5–6 in `consistent.rs`.

use super::Simulation;
use crate::free_surface::DirichletTest;
use crate::kernel::weight;
use crate::operators::monaghan2000::Repulsion;
use crate::operators::{Cloud, iribe_nakaza2010, koshizuka_oka1996 as ko};
use crate::particles::{Kind, Vec3};
use crate::pressure::tanaka_masunaga2010::{self as tm, NO_ROW, Row, Source};
use rayon::prelude::*;

impl Simulation {
    /// Step 4: Dirichlet flags (docs/method.md §7) of every listed particle at r*.
    pub(super) fn dirichlet_flags(&self, n_star: &[f64]) -> Vec<bool> {
        let pp = &self.settings.pressure;
        let test = DirichletTest {
            beta: pp.beta,
            marrone: pp.marrone,
            beta_low: pp.beta_low,
            h: pp.marrone_h * self.radii.l0,
        };
        let (c, nl, r) = (self.cloud(), &self.nl, &self.radii);
        (0..nl.len())
            .into_par_iter()
            .map(|s| {
                test.is_dirichlet(
                    nl.query[s] as usize,
                    n_star[s],
                    nl.near(s),
                    &c,
                    &r.nd,
                    &r.grad,
                )
            })
            .collect()
    }

    /// Step 5a: rows (non-Dirichlet listed particles), source terms and the matrix.
    /// Walls that are Dirichlet (dry, above or beside the liquid) or out of reach carry no
    /// pressure this step: they act as impermeable (Neumann) boundaries in the Laplacian and
    /// the gradient instead of as P = 0 "gas" that would suck the liquid onto them.
    pub(super) fn mark_pressure_walls(&mut self, dirichlet: &[bool]) {
        let mut pk = std::mem::take(&mut self.pressure_kind);
        pk.clear();
        pk.par_extend(
            self.particles
                .kind
                .par_iter()
                .map(|&k| if k == Kind::Wall { Kind::Dummy } else { k }),
        );
        for (s, &i) in self.nl.query.iter().enumerate() {
            if self.particles.kind[i as usize] == Kind::Wall && !dirichlet[s] {
                pk[i as usize] = Kind::Wall;
            }
        }
        self.pressure_kind = pk;
    }

    /// After the solve, walls left without a positive pressure (clipped) do not push the
    /// liquid either: like dry walls they drop out of the gradient and of M_i.
    pub(super) fn release_unpressurised_walls(&mut self) {
        let press = &self.particles.press;
        for (k, &p) in self.pressure_kind.iter_mut().zip(press) {
            if *k == Kind::Wall && p <= 0.0 {
                *k = Kind::Dummy;
            }
        }
    }

    pub(super) fn pressure_cloud(&self) -> Cloud<'_> {
        Cloud {
            pos: &self.particles.pos,
            kind: &self.pressure_kind,
        }
    }

    pub(super) fn assemble_ppe(
        &mut self,
        n_k: &[f64],
        dirichlet: &[bool],
        dt: f64,
    ) -> (crate::pressure::csr::Csr, Vec<f64>, Vec<Row>) {
        let mut row_of = std::mem::take(&mut self.row_of);
        let (c, nl, r) = (self.cloud(), &self.nl, &self.radii);
        let vel = &self.particles.vel;
        let rows: Vec<Row> = (0..nl.len())
            .into_par_iter()
            .filter(|&s| !dirichlet[s])
            .map(|s| {
                let i = nl.query[s] as usize;
                Row {
                    particle: i as u32,
                    div_u: ko::divergence(i, nl.near(s), &c, vel, &r.grad),
                    n_k: n_k[s],
                }
            })
            .collect();
        row_of.clear();
        row_of.resize(self.particles.len(), NO_ROW);
        for (k, row) in rows.iter().enumerate() {
            row_of[row.particle as usize] = k as u32;
        }
        let pp = &self.settings.pressure;
        let src = Source {
            rho: self.liquid.density,
            dt,
            alpha: pp.compressibility,
            gamma: pp.gamma_tm,
            gamma_near_surface: pp.gamma_tm_near_surface,
            n0: r.nd.n0,
        };
        let slot_of = &self.slot_of;
        let pc = self.pressure_cloud();
        let (a, b) = tm::assemble(
            &rows,
            |k| nl.all(slot_of[rows[k].particle as usize] as usize),
            &row_of,
            &pc,
            &r.lap,
            &src,
        );
        self.row_of = row_of;
        (a, b, rows)
    }

    /// Step 5b: write the solution (clipped at 0 if asked); every other particle gets P = 0.
    pub(super) fn store_pressure(&mut self, rows: &[Row], x: &[f64]) {
        let clip = self.settings.pressure.clip_negative;
        let press = &mut self.particles.press;
        press.iter_mut().for_each(|p| *p = 0.0);
        for (row, &v) in rows.iter().zip(x) {
            press[row.particle as usize] = if clip { v.max(0.0) } else { v };
        }
    }

    /// Step 6: `u^{k+1} = u* − (dt/ρ) <grad P>` (docs/method.md §8),
    /// `r^{k+1} = r* + dt (u^{k+1} − u*)`; returns the kinetic energy the correction added [J].
    pub(super) fn correct(&mut self, dt: f64) -> f64 {
        let nf = self.particles.n_fluid();
        let pp = &self.settings.pressure;
        let r = &self.radii;
        let rep = Repulsion {
            eps_neg: pp.monaghan_eps_neg,
            eps_pos: pp.monaghan_eps_pos,
            power: pp.monaghan_power,
            w_l0: weight(r.l0, r.grad.re),
            re: r.grad.re,
        };
        let c = self.pressure_cloud();
        let (nl, press) = (&self.nl, &self.particles.press);
        let rho = self.liquid.density;
        let corrected = pp.corrected_gradient;
        let du: Vec<Vec3> = (0..nf)
            .into_par_iter()
            .map(|i| {
                let g = iribe_nakaza2010::pressure_gradient(
                    i,
                    nl.near(i),
                    &c,
                    press,
                    &r.grad,
                    &rep,
                    corrected,
                );
                g * (-dt / rho)
            })
            .collect();
        self.apply_velocity_change(&du, dt)
    }
}
