//! Jacobi-preconditioned conjugate gradients for the SPD pressure system (docs/method.md §6),
//! warm-started from the previous pressure; deterministic for any thread count.
//!
//! Each iteration makes two parallel passes: the product `q = A p` fused with `p·q`, and one
//! update pass (x, r, z) fused with `r·z` and `r·r`. Work is split in fixed chunks of
//! [`reduce::CHUNK`] rows (a small system runs on one thread, without scheduling overhead),
//! and partial sums are added in chunk order. Mid-sized systems (1,024 rows up to two
//! chunks) use [`super::pcg_halves`] instead.

use super::csr::Csr;
use crate::reduce;

/// Rows per parallel chunk of the solver (fixed for determinism).
const CHUNK: usize = 4096;
/// From this many rows up to two chunks, the solve runs in two halves on two threads
/// ([`super::pcg_halves`]); smaller systems stay on one thread.
const HALVES_MIN: usize = 1024;
use rayon::prelude::*;

/// Outcome of a solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveInfo {
    /// Iterations performed.
    pub iterations: u32,
    /// Final relative residual ‖b − Ax‖ / ‖b‖.
    pub residual: f64,
    /// Whether the tolerance was reached.
    pub converged: bool,
}

/// Solve A x = b to `‖r‖ ≤ tol ‖b‖` with at most `max_iter` iterations, starting from `x`.
pub fn solve(a: &Csr, b: &[f64], x: &mut [f64], tol: f64, max_iter: u32) -> SolveInfo {
    let n = a.n();
    let bnorm = reduce::dot(b, b).sqrt();
    if n == 0 || bnorm == 0.0 {
        x.iter_mut().for_each(|v| *v = 0.0);
        return SolveInfo {
            iterations: 0,
            residual: 0.0,
            converged: true,
        };
    }
    if (HALVES_MIN..2 * CHUNK).contains(&n) {
        let (iterations, rnorm) = super::pcg_halves::solve(a, b, x, tol * bnorm, max_iter);
        return SolveInfo {
            iterations,
            residual: rnorm / bnorm,
            converged: rnorm <= tol * bnorm,
        };
    }
    let inv_diag = a.jacobi();
    let mut r = vec![0.0; n];
    a.mul(x, &mut r);
    for (ri, bi) in r.iter_mut().zip(b) {
        *ri = bi - *ri;
    }
    let mut z: Vec<f64> = r.iter().zip(&inv_diag).map(|(ri, di)| ri * di).collect();
    let mut p = z.clone();
    let mut q = vec![0.0; n];
    let mut rz = reduce::dot(&r, &z);
    let mut rnorm = reduce::dot(&r, &r).sqrt();
    let mut it = 0;
    while rnorm > tol * bnorm && it < max_iter {
        let pq = mul_dot(a, &p, &mut q);
        if pq <= 0.0 || !pq.is_finite() {
            break;
        }
        let alpha = rz / pq;
        let (rz_new, rr) = update(alpha, &p, &q, &inv_diag, x, &mut r, &mut z);
        let beta = rz_new / rz;
        rz = rz_new;
        rnorm = rr.sqrt();
        next_direction(&mut p, &z, beta);
        it += 1;
    }
    SolveInfo {
        iterations: it,
        residual: rnorm / bnorm,
        converged: rnorm <= tol * bnorm,
    }
}

/// `q = A p`, returning `p·q` (chunked, deterministic).
fn mul_dot(a: &Csr, p: &[f64], q: &mut [f64]) -> f64 {
    let parts: Vec<f64> = q
        .par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(c, qc)| {
            let mut s = 0.0;
            for (k, qr) in qc.iter_mut().enumerate() {
                let row = c * CHUNK + k;
                *qr = a.row_dot(row, p);
                s += *qr * p[row];
            }
            s
        })
        .collect();
    parts.iter().sum()
}

/// `p = z + β p` (chunked).
pub(super) fn next_direction(p: &mut [f64], z: &[f64], beta: f64) {
    p.par_chunks_mut(CHUNK)
        .zip(z.par_chunks(CHUNK))
        .for_each(|(pc, zc)| {
            for (pi, zi) in pc.iter_mut().zip(zc) {
                *pi = zi + beta * *pi;
            }
        });
}

/// `x += αp, r −= αq, z = D⁻¹r`, returning `(r·z, r·r)` (chunked, deterministic).
pub(super) fn update(
    alpha: f64,
    p: &[f64],
    q: &[f64],
    inv_diag: &[f64],
    x: &mut [f64],
    r: &mut [f64],
    z: &mut [f64],
) -> (f64, f64) {
    let parts: Vec<(f64, f64)> = x
        .par_chunks_mut(CHUNK)
        .zip(r.par_chunks_mut(CHUNK))
        .zip(z.par_chunks_mut(CHUNK))
        .enumerate()
        .map(|(c, ((xc, rc), zc))| {
            let (mut rz, mut rr) = (0.0, 0.0);
            for k in 0..xc.len() {
                let i = c * CHUNK + k;
                xc[k] += alpha * p[i];
                rc[k] -= alpha * q[i];
                zc[k] = rc[k] * inv_diag[i];
                rz += rc[k] * zc[k];
                rr += rc[k] * rc[k];
            }
            (rz, rr)
        })
        .collect();
    parts
        .iter()
        .fold((0.0, 0.0), |(a, b), (c, d)| (a + c, b + d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    #[test]
    fn pcg_matches_direct_cholesky_solve() {
        // SPD system: graph Laplacian of a random sparse graph plus a positive diagonal.
        let n = 3000;
        let mut rnd = crate::test_rng::uniform(7);
        let mut dense = DMatrix::<f64>::zeros(n, n);
        for i in 0..n {
            for _ in 0..6 {
                let j = (rnd() * n as f64) as usize % n;
                if j != i {
                    let w = 0.1 + rnd();
                    dense[(i, j)] -= w;
                    dense[(j, i)] -= w;
                    dense[(i, i)] += w;
                    dense[(j, j)] += w;
                }
            }
            dense[(i, i)] += 0.01 + 0.1 * rnd();
        }
        let b: Vec<f64> = (0..n).map(|_| rnd() - 0.5).collect();
        let rows: Vec<Vec<(u32, f64)>> = (0..n)
            .map(|i| {
                (0..n)
                    .filter(|&j| dense[(i, j)] != 0.0)
                    .map(|j| (j as u32, dense[(i, j)]))
                    .collect()
            })
            .collect();
        let a = Csr::from_rows(&rows);
        let mut x = vec![0.0; n];
        let info = solve(&a, &b, &mut x, 1e-12, 5000);
        assert!(info.converged, "{info:?}");
        let exact = dense.cholesky().expect("SPD").solve(&DVector::from_vec(b));
        let err = (DVector::from_vec(x) - &exact).norm() / exact.norm();
        assert!(err < 1e-9, "relative error {err}");
    }
}
