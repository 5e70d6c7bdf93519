//! Algebraic-multigrid-preconditioned CG (algebra_linear's AMGCL port) for large pressure
//! systems, where Jacobi-PCG iterations grow like N^{1/3}. The hierarchy is rebuilt for
//! every new matrix (the PPE changes every step). Not bit-reproducible across thread counts.

use super::csr::Csr;
use super::pcg::SolveInfo;
use algebra_linear::sparse::amgcl::{
    AmgParams, KrylovMethod, SolverParams, amg_setup, krylov_solve,
};

/// Solve A x = b with AMG-CG from the initial guess in `x`.
pub fn solve(a: &Csr, b: &[f64], x: &mut [f64], tol: f64, max_iter: u32) -> SolveInfo {
    let row_ptr: Vec<usize> = a.row_ptr.iter().map(|&v| v as usize).collect();
    let col: Vec<usize> = a.col.iter().map(|&v| v as usize).collect();
    let fail = SolveInfo {
        iterations: 0,
        residual: f64::NAN,
        converged: false,
    };
    let Ok(mut amg) = amg_setup(&row_ptr, &col, &a.val, Some(AmgParams::default())) else {
        return fail;
    };
    let params = SolverParams {
        max_iterations: max_iter as usize,
        tolerance: tol,
        ..Default::default()
    };
    match krylov_solve(KrylovMethod::Cg, &mut amg, b, x, params) {
        Ok(r) => SolveInfo {
            iterations: r.iterations as u32,
            residual: r.relative_residual,
            converged: r.converged,
        },
        Err(_) => fail,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn amg_cg_agrees_with_jacobi_pcg_on_a_poisson_problem() {
        // 7-point Laplacian on a 20^3 grid plus a small diagonal shift.
        let n = 20usize;
        let idx = |i: usize, j: usize, k: usize| (i + n * (j + n * k)) as u32;
        let mut rows = Vec::new();
        for k in 0..n {
            for j in 0..n {
                for i in 0..n {
                    let mut r = vec![(idx(i, j, k), 6.01)];
                    for (di, dj, dk) in [
                        (1i64, 0i64, 0i64),
                        (-1, 0, 0),
                        (0, 1, 0),
                        (0, -1, 0),
                        (0, 0, 1),
                        (0, 0, -1),
                    ] {
                        let (a, b, c) = (i as i64 + di, j as i64 + dj, k as i64 + dk);
                        if (0..n as i64).contains(&a)
                            && (0..n as i64).contains(&b)
                            && (0..n as i64).contains(&c)
                        {
                            r.push((idx(a as usize, b as usize, c as usize), -1.0));
                        }
                    }
                    rows.push(r);
                }
            }
        }
        let a = Csr::from_rows(&rows);
        let b: Vec<f64> = (0..a.n()).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
        let mut x_amg = vec![0.0; a.n()];
        let mut x_cg = vec![0.0; a.n()];
        let amg = solve(&a, &b, &mut x_amg, 1e-10, 500);
        let cg = super::super::pcg::solve(&a, &b, &mut x_cg, 1e-10, 5000);
        assert!(amg.converged && cg.converged, "{amg:?} {cg:?}");
        assert!(
            amg.iterations * 3 < cg.iterations,
            "AMG {} vs Jacobi {} iterations",
            amg.iterations,
            cg.iterations
        );
        let err = x_amg
            .iter()
            .zip(&x_cg)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max);
        let scale = x_cg.iter().map(|v| v.abs()).fold(0.0, f64::max);
        assert!(err < 1e-7 * scale, "max difference {err} (scale {scale})");
    }
}
