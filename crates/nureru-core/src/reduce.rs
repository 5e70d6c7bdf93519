//! Deterministic parallel reductions: fixed-size chunks summed in order, so results are
//! bit-identical for any number of threads (the PPE solves rely on it: docs/method.md §6, §9).

use rayon::prelude::*;

/// Elements per chunk of a reduction (fixed, independent of the thread count).
pub const CHUNK: usize = 1024;

/// Σ f(i) for i in 0..n, deterministic.
pub fn sum(n: usize, f: impl Fn(usize) -> f64 + Sync) -> f64 {
    let parts: Vec<f64> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut s = 0.0;
            for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
                s += f(i);
            }
            s
        })
        .collect();
    parts.iter().sum()
}

/// max f(i) for i in 0..n (max is order-independent; NaN propagates as NaN).
pub fn max(n: usize, f: impl Fn(usize) -> f64 + Sync + Send) -> f64 {
    (0..n).into_par_iter().map(f).reduce(
        || f64::NEG_INFINITY,
        |a, b| {
            if a.is_nan() || b.is_nan() {
                f64::NAN
            } else {
                a.max(b)
            }
        },
    )
}

/// Dot product of two slices, deterministic.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    sum(a.len(), |i| a[i] * b[i])
}
