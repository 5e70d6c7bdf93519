//! Jacobi-preconditioned conjugate gradients for the SPD pressure system (METHOD §4.4),
//! warm-started from the previous pressure; deterministic for any thread count.

use super::csr::Csr;
use crate::reduce;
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
    let inv_diag: Vec<f64> = a
        .diagonal()
        .into_par_iter()
        .map(|d| if d != 0.0 { 1.0 / d } else { 1.0 })
        .collect();
    let mut r = vec![0.0; n];
    a.mul(x, &mut r);
    r.par_iter_mut().zip(b).for_each(|(ri, bi)| *ri = bi - *ri);
    let mut z: Vec<f64> = r
        .par_iter()
        .zip(&inv_diag)
        .map(|(ri, di)| ri * di)
        .collect();
    let mut p = z.clone();
    let mut q = vec![0.0; n];
    let mut rz = reduce::dot(&r, &z);
    let mut rnorm = reduce::dot(&r, &r).sqrt();
    let mut it = 0;
    while rnorm > tol * bnorm && it < max_iter {
        a.mul(&p, &mut q);
        let pq = reduce::dot(&p, &q);
        if pq <= 0.0 || !pq.is_finite() {
            break;
        }
        let alpha = rz / pq;
        x.par_iter_mut()
            .zip(&p)
            .for_each(|(xi, pi)| *xi += alpha * pi);
        r.par_iter_mut()
            .zip(&q)
            .for_each(|(ri, qi)| *ri -= alpha * qi);
        z.par_iter_mut()
            .zip(&r)
            .zip(&inv_diag)
            .for_each(|((zi, ri), di)| *zi = ri * di);
        let rz_new = reduce::dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        p.par_iter_mut()
            .zip(&z)
            .for_each(|(pi, zi)| *pi = zi + beta * *pi);
        rnorm = reduce::dot(&r, &r).sqrt();
        it += 1;
    }
    SolveInfo {
        iterations: it,
        residual: rnorm / bnorm,
        converged: rnorm <= tol * bnorm,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    #[test]
    fn pcg_matches_direct_cholesky_solve() {
        // SPD system: graph Laplacian of a random sparse graph plus a positive diagonal.
        let n = 300;
        let mut s = 7u64;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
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
