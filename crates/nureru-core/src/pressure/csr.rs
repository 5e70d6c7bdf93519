//! Compressed sparse row matrix with a parallel, deterministic product.

use rayon::prelude::*;

/// Square sparse matrix in CSR form.
#[derive(Debug, Clone, Default)]
pub struct Csr {
    /// Row start offsets, length n + 1.
    pub row_ptr: Vec<u32>,
    /// Column of each stored entry.
    pub col: Vec<u32>,
    /// Value of each stored entry.
    pub val: Vec<f64>,
}

impl Csr {
    /// The Jacobi preconditioner D⁻¹ (1 where a diagonal entry is 0).
    pub fn jacobi(&self) -> Vec<f64> {
        self.diagonal()
            .iter()
            .map(|&d| if d != 0.0 { 1.0 / d } else { 1.0 })
            .collect()
    }

    /// Number of rows.
    pub fn n(&self) -> usize {
        self.row_ptr.len().saturating_sub(1)
    }
    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.val.len()
    }
    /// Join row blocks built apart (each: row lengths, columns, values), in order; the
    /// entries are copied block by block in parallel, and each block is freed once copied, so
    /// the blocks and the joined matrix are not held in full at once (at 970,000 particles
    /// the matrix is 725 MB; docs/performance.md).
    pub fn from_blocks(blocks: Vec<(Vec<u32>, Vec<u32>, Vec<f64>)>) -> Self {
        let n: usize = blocks.iter().map(|b| b.0.len()).sum();
        let nnz: usize = blocks.iter().map(|b| b.1.len()).sum();
        let mut row_ptr = Vec::with_capacity(n + 1);
        row_ptr.push(0);
        for &l in blocks.iter().flat_map(|b| &b.0) {
            row_ptr.push(row_ptr[row_ptr.len() - 1] + l);
        }
        let (mut col, mut val) = (vec![0u32; nnz], vec![0.0; nnz]);
        let (mut cs, mut vs) = (col.as_mut_slice(), val.as_mut_slice());
        let mut dest = Vec::with_capacity(blocks.len());
        for b in &blocks {
            let (c, c_rest) = cs.split_at_mut(b.1.len());
            let (v, v_rest) = vs.split_at_mut(b.2.len());
            dest.push((c, v));
            (cs, vs) = (c_rest, v_rest);
        }
        dest.into_par_iter()
            .zip(blocks)
            .for_each(|((c, v), (_, bc, bv))| {
                c.copy_from_slice(&bc);
                v.copy_from_slice(&bv);
            });
        Csr { row_ptr, col, val }
    }

    /// Build from per-row (column, value) lists.
    pub fn from_rows(rows: &[Vec<(u32, f64)>]) -> Self {
        let mut m = Csr {
            row_ptr: vec![0],
            ..Default::default()
        };
        for r in rows {
            for &(c, v) in r {
                m.col.push(c);
                m.val.push(v);
            }
            m.row_ptr.push(m.col.len() as u32);
        }
        m
    }
    /// Diagonal entries (0 where absent).
    pub fn diagonal(&self) -> Vec<f64> {
        (0..self.n())
            .map(|r| {
                let (a, b) = (self.row_ptr[r] as usize, self.row_ptr[r + 1] as usize);
                (a..b)
                    .find(|&k| self.col[k] as usize == r)
                    .map_or(0.0, |k| self.val[k])
            })
            .collect()
    }
    /// Columns and values of row `r`. Sliced once, so that the loops over a row need no
    /// bounds check on `col` and `val` (the product is ~60 % of a PPE solve).
    #[inline]
    pub fn row(&self, r: usize) -> (&[u32], &[f64]) {
        let (a, b) = (self.row_ptr[r] as usize, self.row_ptr[r + 1] as usize);
        (&self.col[a..b], &self.val[a..b])
    }

    /// Row `r` of A times x (see [`Csr::row_dot_with`]).
    #[inline]
    pub fn row_dot(&self, r: usize, x: &[f64]) -> f64 {
        self.row_dot_with(r, |c| x[c])
    }

    /// Row `r` of A times the vector whose entry c is `x(c)`.
    ///
    /// Four partial sums over the entries k ≡ 0, 1, 2, 3 (mod 4), added as
    /// `(s0 + s1) + (s2 + s3)`, then the tail in order: a fixed order (deterministic for any
    /// thread count), and four independent add chains instead of one. A single chain made
    /// the product latency-bound (one floating-point add latency per entry): on the paper's
    /// drop (~80 entries per row) the one-thread solve went from 3.76 to 2.77 ms
    /// (`glass-phases/ppe_solve_one_thread`, criterion, old and new in one session).
    #[inline]
    pub fn row_dot_with(&self, r: usize, x: impl Fn(usize) -> f64) -> f64 {
        let (col, val) = self.row(r);
        let mut s = [0.0f64; 4];
        let (cq, ct) = col.split_at(col.len() / 4 * 4);
        let (vq, vt) = val.split_at(cq.len());
        for (c, v) in cq.chunks_exact(4).zip(vq.chunks_exact(4)) {
            for k in 0..4 {
                s[k] += v[k] * x(c[k] as usize);
            }
        }
        let mut tail = 0.0;
        for (&c, &v) in ct.iter().zip(vt) {
            tail += v * x(c as usize);
        }
        (s[0] + s[1]) + (s[2] + s[3]) + tail
    }

    /// y = A x (rows in parallel chunks; each row summed in stored order, so deterministic).
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        y.par_chunks_mut(crate::reduce::CHUNK)
            .enumerate()
            .for_each(|(c, yc)| {
                for (k, yr) in yc.iter_mut().enumerate() {
                    *yr = self.row_dot(c * crate::reduce::CHUNK + k, x);
                }
            });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Blocks joined in parallel give the matrix the rows give one by one, entry for entry.
    #[test]
    fn blocks_join_to_the_same_matrix_as_rows() {
        let rows: Vec<Vec<(u32, f64)>> = (0..1000u32)
            .map(|r| {
                (0..(r % 7))
                    .map(|k| ((r * 31 + k * 17) % 1000, r as f64 - 0.5 * k as f64))
                    .collect()
            })
            .collect();
        let blocks: Vec<(Vec<u32>, Vec<u32>, Vec<f64>)> = rows
            .chunks(64)
            .map(|chunk| {
                let lens = chunk.iter().map(|r| r.len() as u32).collect();
                let cols = chunk.iter().flatten().map(|e| e.0).collect();
                let vals = chunk.iter().flatten().map(|e| e.1).collect();
                (lens, cols, vals)
            })
            .collect();
        let (a, b) = (Csr::from_rows(&rows), Csr::from_blocks(blocks));
        assert_eq!(a.n(), 1000);
        assert!(a.nnz() > 2500, "{} entries", a.nnz());
        assert_eq!((&a.row_ptr, &a.col), (&b.row_ptr, &b.col));
        assert!(
            a.val
                .iter()
                .zip(&b.val)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
    }
}
