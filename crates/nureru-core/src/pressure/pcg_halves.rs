//! Jacobi-PCG for mid-sized systems (about 1,000–8,000 rows, e.g. a 2 mm drop at the
//! paper's resolution) split into two fixed halves of rows.
//!
//! At this size a rayon-parallel iteration gains nothing (measured: 3.50 vs 3.58 ms per
//! solve), because each of the three synchronisations per iteration wakes pool threads.
//! Here the two halves are one `rayon::join` for the whole solve, and meet at a spinning
//! barrier once per synchronisation. (A helper `std::thread` did the same, but it competed
//! for the two cores with rayon's workers, which spin for a while after every parallel pass
//! of the step: its solves were ~40 % slower per iteration inside a run than alone.) The
//! first half waits a little for the second to start; if no pool thread takes it in time
//! (one core, or a pool busy elsewhere), the calling thread runs both halves, so the solve
//! can never hang on a barrier. The arithmetic does not depend on the threads: every reduction is
//! `half 0 + half 1`, each half summed in row order, and the one-thread path
//! ([`set_split`]`(false)`, or a single-core machine) computes exactly the same sums, so
//! results are bit-identical for any thread count.

use super::csr::Csr;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU8, AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Whether solves may use a second pool thread (process-wide; `nureru sweep` turns it off when
/// several runs already share the cores).
static SPLIT: AtomicBool = AtomicBool::new(true);

/// Allow (default) or forbid the second thread of mid-sized solves. Results do not change.
pub fn set_split(on: bool) {
    SPLIT.store(on, Ordering::Relaxed);
}

/// A barrier for two threads that spins briefly, then yields (so an oversubscribed machine
/// still makes progress).
struct SpinBarrier {
    arrived: AtomicUsize,
    generation: AtomicUsize,
}

impl SpinBarrier {
    fn wait(&self) {
        let g = self.generation.load(Ordering::Acquire);
        if self.arrived.fetch_add(1, Ordering::AcqRel) == 1 {
            self.arrived.store(0, Ordering::Relaxed);
            self.generation.fetch_add(1, Ordering::Release);
            return;
        }
        let mut spins = 0u32;
        while self.generation.load(Ordering::Acquire) == g {
            if spins < 2000 {
                std::hint::spin_loop();
                spins += 1;
            } else {
                std::thread::yield_now();
            }
        }
    }
}

/// What the two halves share: the search direction p (each half writes its own rows, both
/// read all of it for A p), the partial dot products, and the barrier.
struct Shared {
    p: Vec<AtomicU64>,
    /// [half][pq, rz, rr]
    partial: [[AtomicU64; 3]; 2],
    barrier: SpinBarrier,
}

impl Shared {
    fn p(&self, j: usize) -> f64 {
        f64::from_bits(self.p[j].load(Ordering::Relaxed))
    }
    fn set_p(&self, j: usize, v: f64) {
        self.p[j].store(v.to_bits(), Ordering::Relaxed);
    }
    fn put(&self, half: usize, k: usize, v: f64) {
        self.partial[half][k].store(v.to_bits(), Ordering::Relaxed);
    }
    fn total(&self, k: usize) -> f64 {
        let get = |h: usize| f64::from_bits(self.partial[h][k].load(Ordering::Relaxed));
        get(0) + get(1)
    }
    /// Both halves have published: with one thread (`split == false`) nobody to wait for.
    fn sync(&self, split: bool) {
        if split {
            self.barrier.wait();
        }
    }
}

/// Rows `lo..hi` of one half and its slices of x, r, z and D⁻¹.
struct Half<'a> {
    id: usize,
    lo: usize,
    x: &'a mut [f64],
    r: Vec<f64>,
    z: Vec<f64>,
    q: Vec<f64>,
    inv_diag: &'a [f64],
}

impl Half<'_> {
    /// `q = (A p)` on this half's rows; publishes `p·q`.
    fn product(&mut self, a: &Csr, s: &Shared) {
        let mut pq = 0.0;
        for (k, q) in self.q.iter_mut().enumerate() {
            let row = self.lo + k;
            let v = a.row_dot_with(row, |c| s.p(c));
            *q = v;
            pq += v * s.p(row);
        }
        s.put(self.id, 0, pq);
    }

    /// `x += αp, r −= αq, z = D⁻¹r`; publishes `r·z` and `r·r`.
    fn update(&mut self, alpha: f64, s: &Shared) {
        let (mut rz, mut rr) = (0.0, 0.0);
        for k in 0..self.x.len() {
            self.x[k] += alpha * s.p(self.lo + k);
            self.r[k] -= alpha * self.q[k];
            self.z[k] = self.r[k] * self.inv_diag[k];
            rz += self.r[k] * self.z[k];
            rr += self.r[k] * self.r[k];
        }
        s.put(self.id, 1, rz);
        s.put(self.id, 2, rr);
    }

    /// `p = z + βp` on this half's rows.
    fn direction(&self, beta: f64, s: &Shared) {
        for (k, z) in self.z.iter().enumerate() {
            let j = self.lo + k;
            s.set_p(j, z + beta * s.p(j));
        }
    }
}

/// The CG iteration of one half; both halves take the same decisions from the same totals.
/// With one thread (`split == false`) `halves` holds both and they alternate.
fn iterate(
    a: &Csr,
    halves: &mut [Half],
    s: &Shared,
    split: bool,
    (tol_abs, max_iter): (f64, u32),
) -> (u32, f64) {
    let (mut rz, mut rr) = (s.total(1), s.total(2));
    let mut it = 0;
    while rr.sqrt() > tol_abs && it < max_iter {
        halves.iter_mut().for_each(|h| h.product(a, s));
        s.sync(split);
        let pq = s.total(0);
        if pq <= 0.0 || !pq.is_finite() {
            break;
        }
        let alpha = rz / pq;
        // The three syncs keep each partial slot from being rewritten before the other half
        // has read it: p·q is rewritten after the third, r·z and r·r after the next first.
        halves.iter_mut().for_each(|h| h.update(alpha, s));
        s.sync(split);
        let rz_new = s.total(1);
        rr = s.total(2);
        let beta = rz_new / rz;
        rz = rz_new;
        halves.iter().for_each(|h| h.direction(beta, s));
        s.sync(split);
        it += 1;
    }
    (it, rr.sqrt())
}

/// Solve A x = b to `‖r‖ ≤ tol_abs` (at most `max_iter` iterations) from the warm start `x`,
/// rows split in two halves (see the module comment).
pub fn solve(a: &Csr, b: &[f64], x: &mut [f64], tol_abs: f64, max_iter: u32) -> (u32, f64) {
    let n = a.n();
    // Halves of equal work (stored entries), not of equal rows: surface rows are short,
    // and the half that finishes first spins at every barrier.
    let half_nnz = a.row_ptr[n] / 2;
    let mid = a.row_ptr.partition_point(|&k| k < half_nnz).clamp(1, n - 1);
    let inv_diag = a.jacobi();
    // r = b − A x, z = D⁻¹ r, p = z (row by row: no reduction involved).
    let r: Vec<f64> = (0..n).map(|i| b[i] - a.row_dot(i, x)).collect();
    let z: Vec<f64> = r.iter().zip(&inv_diag).map(|(r, d)| r * d).collect();
    let s = Shared {
        p: z.iter().map(|v| AtomicU64::new(v.to_bits())).collect(),
        partial: Default::default(),
        barrier: SpinBarrier {
            arrived: AtomicUsize::new(0),
            generation: AtomicUsize::new(0),
        },
    };
    let (x0, x1) = x.split_at_mut(mid);
    let (d0, d1) = inv_diag.split_at(mid);
    let [h0, h1] = [(0, 0, x0, d0), (1, mid, x1, d1)].map(|(id, lo, x, inv_diag)| {
        let rows = lo..lo + x.len();
        let (r, z) = (r[rows.clone()].to_vec(), z[rows].to_vec());
        let (rz, rr) = r
            .iter()
            .zip(&z)
            .fold((0.0, 0.0), |(a, c), (r, z)| (a + r * z, c + r * r));
        s.put(id, 1, rz);
        s.put(id, 2, rr);
        Half {
            id,
            lo,
            q: vec![0.0; x.len()],
            r,
            z,
            x,
            inv_diag,
        }
    });
    let limits = (tol_abs, max_iter);
    if !(SPLIT.load(Ordering::Relaxed) && rayon::current_num_threads() >= 2) {
        return iterate(a, &mut [h0, h1], &s, false, limits);
    }
    // Who runs the second half: decided once, by the first compare-exchange to succeed.
    const PENDING: u8 = 0;
    const HELPER: u8 = 1;
    const ALONE: u8 = 2;
    let state = AtomicU8::new(PENDING);
    let second = Mutex::new(Some(h1));
    let take = || second.lock().map(|mut h| h.take()).ok().flatten();
    let claim = |to: u8| {
        state
            .compare_exchange(PENDING, to, Ordering::AcqRel, Ordering::Acquire)
            .is_ok()
    };
    let (mine, theirs) = rayon::join(
        || {
            let start = Instant::now();
            while state.load(Ordering::Acquire) == PENDING {
                if start.elapsed() > HELPER_WAIT && claim(ALONE) {
                    let h1 = take().expect("the second half is still here");
                    return iterate(a, &mut [h0, h1], &s, false, limits);
                }
                std::hint::spin_loop();
            }
            iterate(a, &mut [h0], &s, true, limits)
        },
        || {
            claim(HELPER).then(|| {
                let h1 = take().expect("the second half is still here");
                iterate(a, &mut [h1], &s, true, limits)
            })
        },
    );
    // Both halves took the same decisions from the same totals.
    debug_assert!(theirs.is_none_or(|t| t == mine));
    mine
}

/// How long the first half waits for a pool thread to start the second (a sleeping rayon
/// worker wakes within tens of microseconds; a solve takes milliseconds).
const HELPER_WAIT: Duration = Duration::from_micros(200);

#[cfg(test)]
mod tests {
    use super::*;

    /// An SPD system: a random weighted graph Laplacian on a ring with chords, plus a
    /// positive diagonal.
    fn system(n: usize) -> (Csr, Vec<f64>) {
        let mut rnd = crate::test_rng::uniform(11);
        let mut rows: Vec<Vec<(u32, f64)>> = (0..n).map(|i| vec![(i as u32, 0.0)]).collect();
        let link = |i: usize, j: usize, w: f64, rows: &mut Vec<Vec<(u32, f64)>>| {
            rows[i][0].1 += w;
            rows[j][0].1 += w;
            rows[i].push((j as u32, -w));
            rows[j].push((i as u32, -w));
        };
        for i in 0..n {
            let w = 0.5 + rnd();
            link(i, (i + 1) % n, w, &mut rows);
            let j = (i + 1 + (rnd() * (n - 2) as f64) as usize) % n;
            if j != i && !rows[i].iter().any(|&(c, _)| c as usize == j) {
                let w = 0.1 + rnd();
                link(i, j, w, &mut rows);
            }
            rows[i][0].1 += 1e-3;
        }
        let b = (0..n).map(|_| rnd() - 0.5).collect();
        (Csr::from_rows(&rows), b)
    }

    /// With and without the second thread the solution is the same to the last bit, and it
    /// solves the system.
    #[test]
    fn two_threads_and_one_give_identical_bits() {
        let (a, b) = system(3001);
        let bnorm = b.iter().map(|v| v * v).sum::<f64>().sqrt();
        let run = |split: bool| {
            set_split(split);
            let mut x = vec![0.0; b.len()];
            let out = solve(&a, &b, &mut x, 1e-10 * bnorm, 5000);
            set_split(true);
            (x, out)
        };
        let (x2, (it2, r2)) = run(true);
        let (x1, (it1, r1)) = run(false);
        assert_eq!((it1, r1.to_bits()), (it2, r2.to_bits()));
        assert!(x1.iter().zip(&x2).all(|(p, q)| p.to_bits() == q.to_bits()));
        let mut ax = vec![0.0; b.len()];
        a.mul(&x2, &mut ax);
        let res = ax
            .iter()
            .zip(&b)
            .map(|(p, q)| (p - q).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            res <= 1.01e-10 * bnorm,
            "residual {res:e} vs {:e}",
            1e-10 * bnorm
        );
    }

    /// With the pool's other thread busy, nobody takes the second half: the caller runs both
    /// halves after its short wait instead of hanging at the barrier, and the bits are those
    /// of a one-thread pool.
    #[test]
    fn a_busy_pool_falls_back_to_the_caller_with_the_same_bits() {
        let (a, b) = system(2001);
        let tol = 1e-10 * b.iter().map(|v| v * v).sum::<f64>().sqrt();
        let solve_in = |threads: usize, busy_neighbour: bool| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("pool");
            let mut x = vec![0.0; b.len()];
            let busy = AtomicBool::new(busy_neighbour);
            let out = pool.install(|| {
                rayon::join(
                    || {
                        while busy.load(Ordering::Acquire) {
                            std::hint::spin_loop();
                        }
                    },
                    || {
                        let out = solve(&a, &b, &mut x, tol, 5000);
                        busy.store(false, Ordering::Release);
                        out
                    },
                )
                .1
            });
            (x, out)
        };
        let (x1, (it1, r1)) = solve_in(1, false);
        let (x2, (it2, r2)) = solve_in(2, true);
        assert!(it1 > 10 && r1 <= tol, "{it1} iterations, residual {r1:e}");
        assert_eq!((it1, r1.to_bits()), (it2, r2.to_bits()));
        assert!(x1.iter().zip(&x2).all(|(p, q)| p.to_bits() == q.to_bits()));
    }
}
