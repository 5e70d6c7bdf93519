//! Tanaka–Masunaga (2010) PPE with quasi-compressibility, docs/method.md §6:
//!
//! `<lap P>_i − (ρα/dt²) P_i = (ρ/dt) <div u*>_i + γ_TM (ρ/dt²) (n0 − n_i^k)/n0`
//!
//! With `gamma_near_surface = false` the γ_TM term is left out of rows next to a Dirichlet
//! liquid particle: their n^k falls short of n0 because the free surface truncates their
//! neighbourhood, and the term would read that as expansion and pull the surface layer in (a
//! deviation, off by default; see docs/known-problems.md, the `kondo` baseline).
//!
//! Dirichlet particles (P = 0) are eliminated: no row, no column, but their weight stays on
//! the diagonal of their neighbours' rows, so the matrix is symmetric positive definite
//! (docs/method.md §6). Rows are divided by the Laplacian coefficient 2d/(λn0) for scaling.

use super::csr::Csr;
use crate::kernel::{LatticeConstants, weight};
use crate::operators::Cloud;
use crate::particles::Kind;
use rayon::prelude::*;

/// Marks a particle without a PPE row.
pub const NO_ROW: u32 = u32::MAX;
/// Rows per parallel assembly chunk (fixed for determinism).
const CHUNK: usize = 256;

/// Physical constants of the source term.
#[derive(Debug, Clone, Copy)]
pub struct Source {
    /// Density ρ [kg/m³].
    pub rho: f64,
    /// Time step [s].
    pub dt: f64,
    /// Compressibility α [1/Pa].
    pub alpha: f64,
    /// Relaxation γ_TM.
    pub gamma: f64,
    /// Apply γ_TM on rows with a Dirichlet liquid neighbour too (false: those rows get the
    /// divergence term only).
    pub gamma_near_surface: bool,
    /// Reference number density n0 of the number-density radius.
    pub n0: f64,
}

/// One unknown of the system.
#[derive(Debug, Clone, Copy)]
pub struct Row {
    /// Particle index.
    pub particle: u32,
    /// `<div u*>` at the particle [1/s].
    pub div_u: f64,
    /// Number density at the start of the step, n^k.
    pub n_k: f64,
}

/// Assemble `A P = b` for `rows`; `nbrs(r)` are row r's neighbours within the Laplacian
/// radius, `row_of[j]` maps a particle to its row (or [`NO_ROW`]).
pub fn assemble<'a>(
    rows: &[Row],
    nbrs: impl Fn(usize) -> &'a [u32] + Sync,
    row_of: &[u32],
    c: &Cloud,
    lap: &LatticeConstants,
    src: &Source,
) -> (Csr, Vec<f64>) {
    let coef = 6.0 / (lap.lambda * lap.n0);
    let diag_extra = src.rho * src.alpha / (coef * src.dt * src.dt);
    type Part = (Vec<u32>, Vec<u32>, Vec<f64>, Vec<f64>);
    let parts: Vec<Part> = rows
        .par_chunks(CHUNK)
        .enumerate()
        .map(|(ci, chunk)| {
            // At most one entry per neighbour and the diagonal: no regrowth while filling.
            let bound: usize = (0..chunk.len())
                .map(|k| nbrs(ci * CHUNK + k).len() + 1)
                .sum();
            let mut lens = Vec::with_capacity(chunk.len());
            let mut cols = Vec::with_capacity(bound);
            let mut vals = Vec::with_capacity(bound);
            let mut rhs = Vec::with_capacity(chunk.len());
            for (k, row) in chunk.iter().enumerate() {
                let r = ci * CHUNK + k;
                let i = row.particle as usize;
                let start = cols.len();
                cols.push(r as u32);
                vals.push(0.0);
                let mut diag = diag_extra;
                let mut by_surface = false;
                for &j in nbrs(r) {
                    let j = j as usize;
                    if !c.kind[j].carries_pressure() {
                        continue;
                    }
                    // A liquid neighbour without a row is a Dirichlet (free-surface) one.
                    by_surface |= row_of[j] == NO_ROW && c.kind[j] == Kind::Fluid;
                    let w = weight((c.pos[j] - c.pos[i]).norm(), lap.re);
                    if w == 0.0 {
                        continue;
                    }
                    diag += w;
                    if row_of[j] != NO_ROW {
                        cols.push(row_of[j]);
                        vals.push(-w);
                    }
                }
                vals[start] = diag;
                lens.push((cols.len() - start) as u32);
                let gamma = if by_surface && !src.gamma_near_surface {
                    0.0
                } else {
                    src.gamma
                };
                let s = src.rho / src.dt * row.div_u
                    + gamma * src.rho / (src.dt * src.dt) * (src.n0 - row.n_k) / src.n0;
                rhs.push(-s / coef);
            }
            // The bound counts dummy and Dirichlet neighbours too: give the excess back
            // before the blocks are joined (their sum is the assembly's peak).
            cols.shrink_to_fit();
            vals.shrink_to_fit();
            (lens, cols, vals, rhs)
        })
        .collect();
    let b = parts.iter().flat_map(|p| &p.3).copied().collect();
    let blocks: Vec<_> = parts.into_iter().map(|(l, c, v, _)| (l, c, v)).collect();
    let a = Csr::from_blocks(blocks);
    (a, b)
}
