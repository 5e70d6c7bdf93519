//! Consistent projection: the pressure as the Lagrange multiplier of the number-density
//! constraints (`pressure.gradient_form = "consistent"`, docs/resting-drop.md).
//!
//! With `ṅ_j = Σ_k w'(r_jk) e_jk·(u_k − u_j)` the exact rate of the number density (L1),
//! the discrete divergence is `D_j(u) = −ṅ_j/κ`, κ = ⅓ Σ |w'| r on the lattice, and the
//! pressure gradient its negative adjoint `G_k(P) = (1/κ) Σ_m (P_k + P_m) |w'| e_km`. Writing
//! `a_jk = ∂D_j/∂u_k` (a 3-vector per pair), `D_j(u) = Σ_k a_jk·u_k`, `G_k(P) = −Σ_m a_mk P_m`
//! and the pressure matrix `L = (dt/ρ) A Aᵀ` (symmetric positive semi-definite; the sum runs
//! over moving particles k only). The solve makes `D(u^{k+1}) = s` on the rows, and since
//! the gradient is the divergence's adjoint the pressure does no net work on a field that
//! meets the constraints: the drop can rest. It replaces the paper's Laplacian PPE (L4) and
//! the difference gradient (L2, I2) of docs/method.md §3; the weight (4) and the number density (L1)
//! are the paper's.

use crate::kernel::LatticeConstants;
use crate::particles::Vec3;
use crate::pressure::tanaka_masunaga2010::NO_ROW;
use crate::reduce::dot;
use rayon::prelude::*;

/// Rows per parallel chunk (fixed, so results do not depend on the thread count).
const CHUNK: usize = 512;

/// |w'(r)| of the weight (4): `2 (1 − r/re) / re`.
#[inline]
pub fn dw(r: f64, re: f64) -> f64 {
    if r < re {
        2.0 * (1.0 - r / re) / re
    } else {
        0.0
    }
}

/// κ = ⅓ Σ_j |w'(r_j)| r_j over the cubic lattice (self excluded), for radius `lc.re`.
pub fn kappa(l0: f64, lc: &LatticeConstants) -> f64 {
    let re = lc.re;
    let k = (re / l0).ceil() as i64 + 1;
    let mut s = 0.0;
    for i in -k..=k {
        for j in -k..=k {
            for m in -k..=k {
                if (i, j, m) == (0, 0, 0) {
                    continue;
                }
                let r = (((i * i + j * j + m * m) as f64).sqrt()) * l0;
                s += dw(r, re) * r;
            }
        }
    }
    s / 3.0
}

/// The operator A (∂D_row/∂u_mover), stored by rows and by movers.
#[derive(Debug, Default, Clone)]
pub struct Operator {
    row_start: Vec<u32>,
    row_mover: Vec<u32>,
    row_coef: Vec<Vec3>,
    mov_start: Vec<u32>,
    mov_row: Vec<u32>,
    mov_coef: Vec<Vec3>,
    /// Particle index of each row.
    row_particle: Vec<u32>,
    /// Row of each mover ([`NO_ROW`] for a Dirichlet liquid particle).
    mover_row: Vec<u32>,
}

impl Operator {
    /// Build A for rows `row_particle` (particle indices) and movers `0..n_movers`;
    /// `near(p)` lists the neighbours (r < re) of particle p.
    pub fn build<'a>(
        row_particle: &[u32],
        n_movers: usize,
        near: impl Fn(usize) -> &'a [u32] + Sync,
        pos: &[Vec3],
        solid_normal: &[Vec3],
        re: f64,
        kappa: f64,
    ) -> Self {
        // Rows: a_jk = c_jk for a moving neighbour k, a_jj = −Σ_k c_jk for a moving row.
        let parts: Vec<(Vec<u32>, Vec<u32>, Vec<Vec3>)> = row_particle
            .par_chunks(CHUNK)
            .map(|chunk| {
                let mut lens = Vec::with_capacity(chunk.len());
                let mut mov = Vec::new();
                let mut coef = Vec::new();
                for &j in chunk {
                    let j = j as usize;
                    let start = mov.len();
                    let mut s = Vec3::zeros();
                    let p = pos[j];
                    for &k in near(j) {
                        let r = pos[k as usize] - p;
                        let d = r.norm();
                        if d <= 0.0 || d >= re {
                            continue;
                        }
                        let c = r * (dw(d, re) / (d * kappa));
                        if (k as usize) < n_movers {
                            s += c;
                            mov.push(k);
                            coef.push(c);
                        } else {
                            // A solid neighbour: only its part along the wall normal (a
                            // smooth wall, free to slide along).
                            let n = solid_normal[k as usize];
                            s += n * c.dot(&n);
                        }
                    }
                    if j < n_movers {
                        mov.push(j as u32);
                        coef.push(-s);
                    }
                    lens.push((mov.len() - start) as u32);
                }
                (lens, mov, coef)
            })
            .collect();
        let nnz: usize = parts.iter().map(|p| p.1.len()).sum();
        let mut op = Operator {
            row_start: Vec::with_capacity(row_particle.len() + 1),
            row_mover: Vec::with_capacity(nnz),
            row_coef: Vec::with_capacity(nnz),
            ..Default::default()
        };
        op.row_start.push(0);
        for (lens, mov, coef) in parts {
            for l in lens {
                let last = *op.row_start.last().unwrap_or(&0);
                op.row_start.push(last + l);
            }
            op.row_mover.extend_from_slice(&mov);
            op.row_coef.extend_from_slice(&coef);
        }
        op.transpose(n_movers);
        op.row_particle = row_particle.to_vec();
        op.mover_row = vec![NO_ROW; n_movers];
        for (r, &j) in row_particle.iter().enumerate() {
            if (j as usize) < n_movers {
                op.mover_row[j as usize] = r as u32;
            }
        }
        op
    }

    /// The mover-side copy (counting sort of the row-side entries by mover).
    fn transpose(&mut self, n_movers: usize) {
        let mut start = vec![0u32; n_movers + 1];
        for &k in &self.row_mover {
            start[k as usize + 1] += 1;
        }
        for k in 0..n_movers {
            start[k + 1] += start[k];
        }
        let mut fill = start.clone();
        let nnz = self.row_mover.len();
        self.mov_row = vec![0; nnz];
        self.mov_coef = vec![Vec3::zeros(); nnz];
        for j in 0..self.n_rows() {
            for e in self.row_start[j] as usize..self.row_start[j + 1] as usize {
                let k = self.row_mover[e] as usize;
                let at = fill[k] as usize;
                self.mov_row[at] = j as u32;
                self.mov_coef[at] = self.row_coef[e];
                fill[k] += 1;
            }
        }
        self.mov_start = start;
    }

    /// Number of rows.
    pub fn n_rows(&self) -> usize {
        self.row_start.len().saturating_sub(1)
    }

    /// Number of movers.
    pub fn n_movers(&self) -> usize {
        self.mov_start.len().saturating_sub(1)
    }

    /// Stored pairs.
    pub fn nnz(&self) -> usize {
        self.row_mover.len()
    }

    /// `D_j(u)` of every row into `out` (u over movers; other particles at rest).
    pub fn divergence_into(&self, u: &[Vec3], out: &mut [f64]) {
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(c, oc)| {
            for (k, o) in oc.iter_mut().enumerate() {
                let j = c * CHUNK + k;
                let mut s = 0.0;
                for e in self.row_start[j] as usize..self.row_start[j + 1] as usize {
                    s += self.row_coef[e].dot(&u[self.row_mover[e] as usize]);
                }
                *o = s;
            }
        });
    }

    /// `Aᵀ p` per mover into `out`: `Σ_m a_mk p_m` (= −G_k(P)).
    pub fn transpose_mul_into(&self, p: &[f64], out: &mut [Vec3]) {
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(c, oc)| {
            for (i, o) in oc.iter_mut().enumerate() {
                let k = c * CHUNK + i;
                let mut s = Vec3::zeros();
                for e in self.mov_start[k] as usize..self.mov_start[k + 1] as usize {
                    s += self.mov_coef[e] * p[self.mov_row[e] as usize];
                }
                *o = s;
            }
        });
    }

    /// Pair entries (weight |a_jk|², the other row or [`NO_ROW`]) of row `j`'s pressure
    /// stabiliser K: the liquid neighbours of the row, itself excluded.
    fn stabiliser_pairs(&self, j: usize) -> impl Iterator<Item = (f64, u32)> + '_ {
        let me = self.row_particle[j];
        (self.row_start[j] as usize..self.row_start[j + 1] as usize)
            .filter(move |&e| self.row_mover[e] != me)
            .map(move |e| {
                let k = self.row_mover[e] as usize;
                (self.row_coef[e].norm_squared(), self.mover_row[k])
            })
    }

    /// `(A Aᵀ + β K) p` into `out` (`t` is scratch over movers). K is the pair Laplacian
    /// `(K p)_j = Σ_k |a_jk|² (p_j − p_k)` over the row's liquid neighbours k, a Dirichlet
    /// neighbour counting with p_k = 0: symmetric positive semi-definite, it gives the
    /// alternating (checkerboard) pressure modes that A Aᵀ leaves free a stiffness of their
    /// own (Brezzi–Pitkäranta pressure stabilisation, docs/resting-drop.md).
    pub fn normal_mul_into(&self, p: &[f64], beta: f64, t: &mut [Vec3], out: &mut [f64]) {
        self.transpose_mul_into(p, t);
        self.divergence_into(t, out);
        if beta == 0.0 {
            return;
        }
        out.par_chunks_mut(CHUNK).enumerate().for_each(|(c, oc)| {
            for (i, o) in oc.iter_mut().enumerate() {
                let j = c * CHUNK + i;
                let mut s = 0.0;
                for (w, r) in self.stabiliser_pairs(j) {
                    let pk = if r == NO_ROW { 0.0 } else { p[r as usize] };
                    s += w * (p[j] - pk);
                }
                *o += beta * s;
            }
        });
    }

    /// Diagonal of A Aᵀ + β K.
    pub fn diag(&self, beta: f64) -> Vec<f64> {
        (0..self.n_rows())
            .into_par_iter()
            .map(|j| {
                let a: f64 = (self.row_start[j] as usize..self.row_start[j + 1] as usize)
                    .map(|e| self.row_coef[e].norm_squared())
                    .sum();
                let k: f64 = self.stabiliser_pairs(j).map(|(w, _)| w).sum();
                a + beta * k
            })
            .collect()
    }
}

/// Solve `(scale (A Aᵀ + β K) + shift I) x = b` by Jacobi-preconditioned CG from `x`, to
/// `‖r‖ ≤ tol ‖b‖`; returns (iterations, relative residual).
#[allow(clippy::too_many_arguments)]
pub fn solve(
    op: &Operator,
    scale: f64,
    beta: f64,
    shift: f64,
    b: &[f64],
    x: &mut [f64],
    tol: f64,
    max_iter: u32,
) -> (u32, f64) {
    let n = b.len();
    let bnorm = dot(b, b).sqrt();
    if n == 0 || bnorm == 0.0 {
        x.iter_mut().for_each(|v| *v = 0.0);
        return (0, 0.0);
    }
    let mut t = vec![Vec3::zeros(); op.n_movers()];
    let mul = |p: &[f64], t: &mut [Vec3], q: &mut [f64]| {
        op.normal_mul_into(p, beta, t, q);
        q.par_chunks_mut(CHUNK)
            .zip(p.par_chunks(CHUNK))
            .for_each(|(qc, pc)| {
                for (qi, pi) in qc.iter_mut().zip(pc) {
                    *qi = scale * *qi + shift * pi;
                }
            });
    };
    let inv: Vec<f64> = op
        .diag(beta)
        .iter()
        .map(|d| 1.0 / (scale * d + shift))
        .collect();
    let mut q = vec![0.0; n];
    mul(x, &mut t, &mut q);
    let mut r: Vec<f64> = b.iter().zip(&q).map(|(b, a)| b - a).collect();
    let mut z: Vec<f64> = r.iter().zip(&inv).map(|(r, d)| r * d).collect();
    let mut p = z.clone();
    let mut rz = dot(&r, &z);
    let mut rnorm = dot(&r, &r).sqrt();
    let mut it = 0;
    while rnorm > tol * bnorm && it < max_iter {
        mul(&p, &mut t, &mut q);
        let pq = dot(&p, &q);
        if pq <= 0.0 || !pq.is_finite() {
            break;
        }
        let alpha = rz / pq;
        let (rz_new, rr) = super::pcg::update(alpha, &p, &q, &inv, x, &mut r, &mut z);
        rnorm = rr.sqrt();
        let beta = rz_new / rz;
        rz = rz_new;
        super::pcg::next_direction(&mut p, &z, beta);
        it += 1;
    }
    (it, rnorm / bnorm)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 9³ block of the cubic lattice (l0 = 1), its neighbour lists within `re`, and κ.
    fn block(re: f64) -> (Vec<Vec3>, Vec<Vec<u32>>, f64) {
        let mut pos = Vec::new();
        for i in 0..9 {
            for j in 0..9 {
                for k in 0..9 {
                    pos.push(Vec3::new(i as f64, j as f64, k as f64));
                }
            }
        }
        let near = (0..pos.len())
            .map(|a| {
                (0..pos.len() as u32)
                    .filter(|&b| b as usize != a && (pos[b as usize] - pos[a]).norm() < re)
                    .collect()
            })
            .collect();
        (pos, near, kappa(1.0, &LatticeConstants::compute(1.0, re)))
    }

    fn operator(pos: &[Vec3], near: &[Vec<u32>], re: f64, kappa: f64) -> Operator {
        let rows: Vec<u32> = (0..pos.len() as u32).collect();
        Operator::build(&rows, pos.len(), |p| &near[p][..], pos, &[], re, kappa)
    }

    /// κ makes D the divergence: D(x) = 3 and D(const) = 0 at a particle with a full
    /// neighbourhood (the centre of the block).
    #[test]
    fn divergence_of_linear_fields_is_exact_inside_the_lattice() {
        let re = 3.1;
        let (pos, near, kappa) = block(re);
        let op = operator(&pos, &near, re, kappa);
        let centre = pos
            .iter()
            .position(|p| *p == Vec3::new(4.0, 4.0, 4.0))
            .unwrap();
        let mut d = vec![0.0; pos.len()];
        op.divergence_into(&pos, &mut d);
        assert!((d[centre] - 3.0).abs() < 1e-12, "D(x) = {}", d[centre]);
        let uniform = vec![Vec3::new(0.3, -1.0, 2.0); pos.len()];
        op.divergence_into(&uniform, &mut d);
        assert!(d.iter().all(|v| v.abs() < 1e-12), "D(const) ≠ 0");
    }

    /// The stored transpose is the adjoint: Σ_k u_k·(Aᵀp)_k = Σ_j p_j (Au)_j, which makes the
    /// pressure's work on the liquid equal to −Σ P D(u) (no energy from the projection).
    #[test]
    fn gradient_is_the_negative_adjoint_of_the_divergence() {
        let re = 2.1;
        let (pos, near, kappa) = block(re);
        let op = operator(&pos, &near, re, kappa);
        let u: Vec<Vec3> = (0..pos.len())
            .map(|i| {
                let t = i as f64;
                Vec3::new((1.3 * t).sin(), (0.7 * t).cos(), (2.9 * t).sin())
            })
            .collect();
        let p: Vec<f64> = (0..pos.len()).map(|i| (0.37 * i as f64).cos()).collect();
        let mut au = vec![0.0; pos.len()];
        op.divergence_into(&u, &mut au);
        let mut atp = vec![Vec3::zeros(); pos.len()];
        op.transpose_mul_into(&p, &mut atp);
        let lhs: f64 = u.iter().zip(&atp).map(|(a, b)| a.dot(b)).sum();
        let rhs: f64 = p.iter().zip(&au).map(|(a, b)| a * b).sum();
        assert!(
            (lhs - rhs).abs() < 1e-10 * rhs.abs().max(1.0),
            "{lhs} vs {rhs}"
        );
    }

    /// The solve meets its tolerance: ‖(s A Aᵀ + c) x − b‖ ≤ tol ‖b‖.
    #[test]
    fn the_solve_reaches_its_tolerance() {
        let re = 2.1;
        let (pos, near, kappa) = block(re);
        let op = operator(&pos, &near, re, kappa);
        let b: Vec<f64> = (0..pos.len()).map(|i| (0.11 * i as f64).sin()).collect();
        let mut x = vec![0.0; b.len()];
        let (its, res) = solve(&op, 2.0, 0.0, 0.5, &b, &mut x, 1e-8, 500);
        let mut t = vec![Vec3::zeros(); pos.len()];
        op.transpose_mul_into(&x, &mut t);
        let mut q = vec![0.0; b.len()];
        op.divergence_into(&t, &mut q);
        let r: f64 = q
            .iter()
            .zip(&x)
            .zip(&b)
            .map(|((q, x), b)| (2.0 * q + 0.5 * x - b).powi(2))
            .sum::<f64>()
            .sqrt();
        let bn: f64 = b.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!(its < 500 && res <= 1e-8, "{its} iterations, residual {res}");
        assert!(r <= 1.1e-8 * bn, "true residual {r}");
    }
    /// The stabiliser K is symmetric positive semi-definite, and it stiffens the alternating
    /// pressure mode that A Aᵀ leaves free: at the centre of the block, (A Aᵀ p) = 0 for
    /// p = (−1)^(i+j+k) while ((A Aᵀ + K) p) is of the order of the diagonal.
    #[test]
    fn the_stabiliser_closes_the_checkerboard_mode() {
        let re = 2.1;
        let (pos, near, kappa) = block(re);
        let op = operator(&pos, &near, re, kappa);
        let n = pos.len();
        let mut t = vec![Vec3::zeros(); n];
        let mul = |p: &[f64], beta: f64, t: &mut [Vec3]| {
            let mut q = vec![0.0; n];
            op.normal_mul_into(p, beta, t, &mut q);
            q
        };
        let a: Vec<f64> = (0..n).map(|i| (0.37 * i as f64).cos()).collect();
        let b: Vec<f64> = (0..n).map(|i| (1.9 * i as f64).sin()).collect();
        let (ka, kb) = (mul(&a, 1.0, &mut t), mul(&b, 1.0, &mut t));
        let (aa, ab) = (mul(&a, 0.0, &mut t), mul(&b, 0.0, &mut t));
        let k = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(u, v)| u - v).collect::<Vec<_>>();
        let (ka, kb) = (k(&ka, &aa), k(&kb, &ab));
        let sym = (dot(&b, &ka) - dot(&a, &kb)).abs();
        assert!(sym < 1e-10 * dot(&a, &ka).abs(), "asymmetry {sym}");
        assert!(dot(&a, &ka) > 0.0 && dot(&b, &kb) > 0.0);
        let centre = pos
            .iter()
            .position(|p| *p == Vec3::new(4.0, 4.0, 4.0))
            .unwrap();
        let cb: Vec<f64> = pos
            .iter()
            .map(|p| {
                if (p.x + p.y + p.z) as i64 % 2 == 0 {
                    1.0
                } else {
                    -1.0
                }
            })
            .collect();
        let d = op.diag(0.0)[centre];
        let free = mul(&cb, 0.0, &mut t)[centre];
        let held = mul(&cb, 1.0, &mut t)[centre];
        assert!(free.abs() < 1e-12 * d, "A Aᵀ p = {free}");
        assert!(
            held.abs() > 0.2 * d,
            "(A Aᵀ + K) p = {held} against diagonal {d}"
        );
    }
}
