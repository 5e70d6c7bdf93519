//! Steps 5–6 of docs/method.md §4 with the consistent projection (`pressure.gradient_form =
//! "consistent"`, `crate::pressure::projection`, docs/resting-drop.md): rows are the liquid
//! particles that are not Dirichlet (I3); the source is Tanaka–Masunaga's γ(n^k − n0)/n0 term
//! (L4) in the projection's units minus the divergence of u*; a wall particle enters through
//! the part of its pair term along its outward normal (a smooth, free-slip wall).

use super::Simulation;
use crate::particles::{Kind, Vec3};
use crate::pressure::pcg::SolveInfo;
use crate::pressure::projection::{self, Operator};
use crate::pressure::tanaka_masunaga2010::NO_ROW;

impl Simulation {
    /// Solve for the pressure on the non-Dirichlet liquid particles and correct the
    /// velocities, with the operator built at the liquid positions `fluid_k` (r^k; they are
    /// swapped in for the build and back, so `fluid_k` is unchanged); returns (solve info,
    /// rows, kinetic energy added).
    pub(super) fn consistent_projection(
        &mut self,
        n_k: &[f64],
        dirichlet: &[bool],
        fluid_k: &mut [Vec3],
        dt: f64,
    ) -> (SolveInfo, usize, f64) {
        let nf = self.particles.n_fluid();
        self.particles.pos[..nf].swap_with_slice(fluid_k);
        let (nl, kind) = (&self.nl, &self.particles.kind);
        let rows: Vec<u32> = (0..nl.len())
            .filter(|&s| !dirichlet[s] && kind[nl.query[s] as usize] == Kind::Fluid)
            .map(|s| nl.query[s])
            .collect();
        let mut row_of = std::mem::take(&mut self.row_of);
        row_of.clear();
        row_of.resize(self.particles.len(), NO_ROW);
        for (r, &i) in rows.iter().enumerate() {
            row_of[i as usize] = r as u32;
        }
        let re = self.radii.grad.re;
        let kappa = projection::kappa(self.radii.l0, &self.radii.grad);
        let slot_of = &self.slot_of;
        let near = |p: usize| nl.near(slot_of[p] as usize);
        let pos = &self.particles.pos;
        let op = Operator::build(&rows, nf, near, pos, &self.solid_normal, re, kappa);
        self.particles.pos[..nf].swap_with_slice(fluid_k);
        let pp = self.settings.pressure.clone();
        let n0 = self.radii.nd.n0;
        let mut div = vec![0.0; rows.len()];
        op.divergence_into(&self.particles.vel[..nf], &mut div);
        let b: Vec<f64> = rows
            .iter()
            .zip(&div)
            .map(|(&i, d)| {
                let s = slot_of[i as usize] as usize;
                let by_surface = nl
                    .near(s)
                    .iter()
                    .any(|&j| kind[j as usize] == Kind::Fluid && row_of[j as usize] == NO_ROW);
                let g = if by_surface && !pp.gamma_tm_near_surface {
                    0.0
                } else {
                    pp.gamma_tm
                };
                g * (n_k[s] - n0) / (kappa * dt) - d
            })
            .collect();
        let rho = self.liquid.density;
        let mut x: Vec<f64> = rows
            .iter()
            .map(|&i| self.particles.press[i as usize])
            .collect();
        let (iterations, residual) = projection::solve(
            &op,
            dt / rho,
            pp.stabilisation,
            pp.compressibility / dt,
            &b,
            &mut x,
            pp.tolerance,
            pp.max_iterations,
        );
        let press = &mut self.particles.press;
        press.iter_mut().for_each(|p| *p = 0.0);
        for (&i, v) in rows.iter().zip(x.iter_mut()) {
            if pp.clip_negative {
                *v = v.max(0.0);
            }
            press[i as usize] = *v;
        }
        let mut t = vec![Vec3::zeros(); nf];
        op.transpose_mul_into(&x, &mut t);
        let du: Vec<Vec3> = t.iter().map(|v| v * (dt / rho)).collect();
        self.row_of = row_of;
        let n = rows.len();
        let gain = self.apply_velocity_change(&du, dt);
        (
            SolveInfo {
                iterations,
                residual,
                converged: residual <= pp.tolerance,
            },
            n,
            gain,
        )
    }
}

/// Outward unit normals of the solid particles: away from the centroid of the solid
/// particles within `radius` (zero for fluid, or where the centroid is the particle).
pub(super) fn solid_normals(p: &crate::particles::Particles, radius: f64) -> Vec<Vec3> {
    use std::collections::HashMap;
    let key = |x: &Vec3| {
        (
            (x.x / radius).floor() as i64,
            (x.y / radius).floor() as i64,
            (x.z / radius).floor() as i64,
        )
    };
    let mut cells: HashMap<(i64, i64, i64), Vec<usize>> = HashMap::new();
    for i in 0..p.len() {
        if p.kind[i].is_solid() {
            cells.entry(key(&p.pos[i])).or_default().push(i);
        }
    }
    (0..p.len())
        .map(|i| {
            if !p.kind[i].is_solid() {
                return Vec3::zeros();
            }
            let (a, b, c) = key(&p.pos[i]);
            let mut sum = Vec3::zeros();
            for da in -1..=1 {
                for db in -1..=1 {
                    for dc in -1..=1 {
                        if let Some(v) = cells.get(&(a + da, b + db, c + dc)) {
                            for &j in v {
                                let r = p.pos[j] - p.pos[i];
                                if j != i && r.norm() < radius {
                                    sum += r;
                                }
                            }
                        }
                    }
                }
            }
            let n = sum.norm();
            if n > 1e-9 * radius {
                -sum / n
            } else {
                Vec3::zeros()
            }
        })
        .collect()
}
