//! Uniform cell grid and fixed-radius neighbour lists (O(N)). The step keeps Verlet
//! candidate lists (radius r_max + skin) and filters them every step
//! ([`NeighborLists::filtered`]); the cell search runs only when a particle has moved more
//! than half the skin.
//!
//! Cells have edge `r_max / CELLS_PER_RADIUS`; a query scans the `(2·2+1)^3` surrounding cells
//! (more when it asks for a larger radius than the grid's),
//! one contiguous run of cells per (y, z) row. Static solid particles are binned once; fluid
//! particles are binned every step, so wall particles far from any fluid cost nothing.
//!
//! Lists are CSR with a "near" part (r < `r_near`, the 2.1 l0 operators) first and the "far"
//! part (r_near ≤ r < r_max) after it, so 2.1 l0 loops never touch 3.1 l0 neighbours.

use crate::particles::Vec3;
use rayon::prelude::*;

/// Cells per largest influence radius along each axis.
const CELLS_PER_RADIUS: i64 = 2;
/// Query particles per parallel chunk (fixed, so lists are identical for any thread count).
const CHUNK: usize = 256;

/// Geometry of the uniform grid covering the domain.
#[derive(Debug, Clone)]
pub struct CellGrid {
    origin: Vec3,
    cell: f64,
    dims: [i64; 3],
}

impl CellGrid {
    /// Grid over the box `[min, max]` for neighbour radius `r_max`.
    pub fn new(min: Vec3, max: Vec3, r_max: f64) -> Self {
        let cell = r_max / CELLS_PER_RADIUS as f64;
        let ext = max - min;
        let dims = [0, 1, 2].map(|a| ((ext[a] / cell).floor() as i64 + 1).max(1));
        Self {
            origin: min,
            cell,
            dims,
        }
    }

    /// Distance from coordinate `v` (axis `a`) to the slab of cell index `k`, 0 inside it.
    #[inline]
    fn gap(&self, v: f64, k: i64, a: usize) -> f64 {
        let lo = self.origin[a] + k as f64 * self.cell;
        (lo - v).max(v - (lo + self.cell)).max(0.0)
    }

    /// Number of cells.
    pub fn n_cells(&self) -> usize {
        (self.dims[0] * self.dims[1] * self.dims[2]) as usize
    }

    /// Integer cell coordinates of a position (may lie outside the grid).
    #[inline]
    fn coords(&self, p: &Vec3) -> [i64; 3] {
        [0, 1, 2].map(|a| ((p[a] - self.origin[a]) / self.cell).floor() as i64)
    }

    /// Linear cell index, `None` outside the grid (or for non-finite positions).
    #[inline]
    pub fn cell_of(&self, p: &Vec3) -> Option<usize> {
        if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
            return None;
        }
        let c = self.coords(p);
        if (0..3).all(|a| c[a] >= 0 && c[a] < self.dims[a]) {
            Some((c[0] + self.dims[0] * (c[1] + self.dims[1] * c[2])) as usize)
        } else {
            None
        }
    }
}

/// Particles binned by cell (counting sort) over the box of cells they occupy:
/// `items[start[c]..start[c+1]]` are in local cell `c`. Keeping only the occupied box makes
/// the offsets small and cache-resident (the domain of `droplet-paper` has 292k cells, its
/// fluid only a few thousand).
#[derive(Debug, Clone, Default)]
pub struct Bins {
    /// Lowest cell coordinates of the box.
    lo: [i64; 3],
    /// Box size in cells (0 when empty).
    dims: [i64; 3],
    start: Vec<u32>,
    items: Vec<u32>,
    /// Positions of `items`, in the same order: the query loop streams them contiguously.
    pos: Vec<Vec3>,
}

impl Bins {
    /// Heap bytes the bins hold.
    pub fn heap_bytes(&self) -> usize {
        4 * (self.start.capacity() + self.items.capacity())
            + std::mem::size_of::<Vec3>() * self.pos.capacity()
    }

    /// Bin particles `indices` (all inside the grid). Order inside a cell follows `indices`.
    pub fn build(
        grid: &CellGrid,
        pos: &[Vec3],
        indices: impl Iterator<Item = usize> + Clone,
    ) -> Self {
        let (mut lo, mut hi) = ([i64::MAX; 3], [i64::MIN; 3]);
        for i in indices.clone() {
            let c = grid.coords(&pos[i]);
            for a in 0..3 {
                lo[a] = lo[a].min(c[a]);
                hi[a] = hi[a].max(c[a]);
            }
        }
        if lo[0] > hi[0] {
            return Self::default();
        }
        let dims = [0, 1, 2].map(|a| hi[a] - lo[a] + 1);
        let local = |p: &Vec3| {
            let c = grid.coords(p);
            ((c[0] - lo[0]) + dims[0] * ((c[1] - lo[1]) + dims[1] * (c[2] - lo[2]))) as usize
        };
        let nc = (dims[0] * dims[1] * dims[2]) as usize;
        let mut count = vec![0u32; nc + 1];
        for i in indices.clone() {
            count[local(&pos[i]) + 1] += 1;
        }
        for c in 0..nc {
            count[c + 1] += count[c];
        }
        let mut fill = count.clone();
        let mut items = vec![0u32; count[nc] as usize];
        for i in indices {
            let c = local(&pos[i]);
            items[fill[c] as usize] = i as u32;
            fill[c] += 1;
        }
        let bpos = items.iter().map(|&i| pos[i as usize]).collect();
        Self {
            lo,
            dims,
            start: count,
            items,
            pos: bpos,
        }
    }

    /// Item range of the cells `x0..=x1` of global row (y, z), or `None` outside the box.
    #[inline]
    fn row(&self, x0: i64, x1: i64, y: i64, z: i64) -> Option<std::ops::Range<usize>> {
        let (ly, lz) = (y - self.lo[1], z - self.lo[2]);
        if ly < 0 || ly >= self.dims[1] || lz < 0 || lz >= self.dims[2] {
            return None;
        }
        let a = (x0 - self.lo[0]).max(0);
        let b = (x1 - self.lo[0]).min(self.dims[0] - 1);
        if a > b {
            return None;
        }
        let base = self.dims[0] * (ly + self.dims[1] * lz);
        Some(self.start[(base + a) as usize] as usize..self.start[(base + b + 1) as usize] as usize)
    }

    /// Particle indices in cell-sorted order.
    pub fn sorted(&self) -> &[u32] {
        &self.items
    }
}

/// CSR neighbour lists of a set of query particles.
#[derive(Debug, Clone, Default)]
pub struct NeighborLists {
    /// Query particle indices, in list order.
    pub query: Vec<u32>,
    start: Vec<u32>,
    near_end: Vec<u32>,
    j: Vec<u32>,
}

impl NeighborLists {
    /// Heap bytes the lists hold (capacities, not lengths).
    pub fn heap_bytes(&self) -> usize {
        4 * (self.query.capacity()
            + self.start.capacity()
            + self.near_end.capacity()
            + self.j.capacity())
    }

    /// Neighbours of query slot `q` with r < r_near.
    #[inline]
    pub fn near(&self, q: usize) -> &[u32] {
        &self.j[self.start[q] as usize..self.near_end[q] as usize]
    }
    /// All neighbours of query slot `q` (r < r_max).
    #[inline]
    pub fn all(&self, q: usize) -> &[u32] {
        &self.j[self.start[q] as usize..self.start[q + 1] as usize]
    }
    /// Neighbours of query slot `q` with r_near ≤ r < r_max.
    #[inline]
    pub fn far(&self, q: usize) -> &[u32] {
        &self.j[self.near_end[q] as usize..self.start[q + 1] as usize]
    }
    /// Number of query particles.
    pub fn len(&self) -> usize {
        self.query.len()
    }
    /// True without query particles.
    pub fn is_empty(&self) -> bool {
        self.query.is_empty()
    }
    /// Total number of stored pairs.
    pub fn pairs(&self) -> usize {
        self.j.len()
    }

    /// Append the lists of another query set after these.
    pub fn append(&mut self, other: NeighborLists) {
        let base = self.j.len() as u32;
        if self.start.is_empty() {
            self.start.push(0);
        }
        self.query.extend_from_slice(&other.query);
        self.near_end
            .extend(other.near_end.iter().map(|e| e + base));
        self.start
            .extend(other.start.iter().skip(1).map(|e| e + base));
        self.j.extend_from_slice(&other.j);
    }

    /// The exact lists (near part r² < `r_near2`, then r² < `r_max2`) of the query slots
    /// `slots`, taken from these lists built with a larger radius (Verlet candidates):
    /// order within each part follows the candidates, so the result does not depend on the
    /// thread count.
    pub fn filtered(&self, slots: &[u32], pos: &[Vec3], r_near2: f64, r_max2: f64) -> Self {
        self.filtered_with(slots, pos, (r_near2, r_max2), |_| (&[], &[]))
    }

    /// [`NeighborLists::filtered`], with `known(i)` = the (near, far) neighbours of query
    /// particle i that are not among the candidates (e.g. the static solid neighbours of a
    /// wall particle) appended to the near and far parts.
    pub fn filtered_with<'a>(
        &self,
        slots: &[u32],
        pos: &[Vec3],
        (r_near2, r_max2): (f64, f64),
        known: impl Fn(u32) -> (&'a [u32], &'a [u32]) + Sync,
    ) -> Self {
        // The filtered lists are shorter than the candidates, plus the known neighbours.
        let per_query = self.pairs() / self.len().max(1) + 64;
        let chunks = chunked_lists(slots, per_query, |s, near, far| {
            let i = self.query[s as usize];
            let p = pos[i as usize];
            let cand = self.all(s as usize);
            let at = cand.iter().map(|&j| pos[j as usize]);
            split_by_distance(cand, at, p, u32::MAX, (r_near2, r_max2), near, far);
            let (kn, kf) = known(i);
            near.extend_from_slice(kn);
            far.extend_from_slice(kf);
        });
        let query = slots.iter().map(|&s| self.query[s as usize]).collect();
        Self::from_chunks(query, chunks)
    }

    /// Lists of the particles `targets` (of `n` particles in all) holding every query particle
    /// whose list contains them: the transpose of these lists restricted to `targets`, each
    /// list in query order, all in the near part. For lists of one radius it equals a search
    /// from the targets among the query particles (distance is symmetric) at a fraction of
    /// its cost.
    pub fn transposed(&self, targets: Vec<u32>, n: usize) -> Self {
        let mut slot = vec![u32::MAX; n];
        for (k, &t) in targets.iter().enumerate() {
            slot[t as usize] = k as u32;
        }
        let mut start = vec![0u32; targets.len() + 1];
        for &j in &self.j {
            if let Some(s) = slot.get(j as usize).filter(|&&s| s != u32::MAX) {
                start[*s as usize + 1] += 1;
            }
        }
        for k in 1..start.len() {
            start[k] += start[k - 1];
        }
        let mut fill = start.clone();
        let mut j = vec![0u32; *start.last().unwrap_or(&0) as usize];
        for q in 0..self.len() {
            for &t in self.all(q) {
                let s = slot[t as usize];
                if s != u32::MAX {
                    j[fill[s as usize] as usize] = self.query[q];
                    fill[s as usize] += 1;
                }
            }
        }
        Self {
            query: targets,
            near_end: start[1..].to_vec(),
            start,
            j,
        }
    }

    /// Concatenate per-chunk (lengths, near lengths, indices) into one CSR.
    fn from_chunks(query: Vec<u32>, chunks: Vec<(Vec<u32>, Vec<u32>, Vec<u32>)>) -> Self {
        let mut start = Vec::with_capacity(query.len() + 1);
        let mut near_end = Vec::with_capacity(query.len());
        let total: usize = chunks.iter().map(|c| c.2.len()).sum();
        let mut j = Vec::with_capacity(total);
        start.push(0u32);
        for (lens, nears, out) in chunks {
            for (l, n) in lens.iter().zip(&nears) {
                let s = *start.last().expect("start non-empty");
                near_end.push(s + n);
                start.push(s + l);
            }
            j.extend_from_slice(&out);
        }
        Self {
            query,
            start,
            near_end,
            j,
        }
    }

    /// Find, for every particle in `query`, its neighbours among the particles of all `bins`
    /// (self excluded), at squared distance < `r_max2`; the near part has r² < `r_near2`.
    pub fn build(
        grid: &CellGrid,
        pos: &[Vec3],
        bins: &[&Bins],
        query: Vec<u32>,
        r_near2: f64,
        r_max2: f64,
    ) -> Self {
        // Cells to scan on each side: enough for r_max, also when r_max exceeds the radius
        // the grid was made for (Verlet candidates with a skin).
        let reach = ((r_max2.sqrt() / grid.cell - 1e-9).ceil() as i64).max(1);
        // A sphere of 3.5 l0 (r_max + skin) holds ~180 lattice points; longer lists regrow.
        let chunks = chunked_lists(&query, 192, |qi, out, far| {
            let p = pos[qi as usize];
            let c = grid.coords(&p);
            // The (bin, item range) of every row the sphere reaches, so that the output is
            // sized once per query instead of once per row (the rows are short).
            let mut rows: Vec<(usize, std::ops::Range<usize>)> = Vec::with_capacity(64);
            for dz in -reach..=reach {
                let z = c[2] + dz;
                if z < 0 || z >= grid.dims[2] {
                    continue;
                }
                let gz = grid.gap(p.z, z, 2);
                for dy in -reach..=reach {
                    let y = c[1] + dy;
                    if y < 0 || y >= grid.dims[1] {
                        continue;
                    }
                    // Only the x extent the sphere of radius r_max reaches in this row.
                    let gy = grid.gap(p.y, y, 1);
                    let rem = r_max2 - gy * gy - gz * gz;
                    if rem < 0.0 {
                        continue;
                    }
                    let half = rem.sqrt();
                    let x0 = (((p.x - half - grid.origin.x) / grid.cell).floor() as i64).max(0);
                    let x1 = (((p.x + half - grid.origin.x) / grid.cell).floor() as i64)
                        .min(grid.dims[0] - 1);
                    if x0 > x1 {
                        continue;
                    }
                    for (k, b) in bins.iter().enumerate() {
                        if let Some(range) = b.row(x0, x1, y, z) {
                            rows.push((k, range));
                        }
                    }
                }
            }
            let total: usize = rows.iter().map(|(_, r)| r.len()).sum();
            let mut cursor = Cursor::open(out, far, total);
            for (k, range) in rows {
                let b = bins[k];
                let at = b.pos[range.clone()].iter().copied();
                cursor.split(&b.items[range], at, p, qi, (r_near2, r_max2));
            }
            cursor.close();
        });
        Self::from_chunks(query, chunks)
    }
}

/// Per-chunk (lengths, near lengths, indices) of the lists of `queries`: `fill(q, near, far)`
/// appends query q's near neighbours to `near` and its far ones to `far` (which starts
/// empty); the far part is stored after the near part. Fixed chunks keep the lists
/// independent of the thread count. `per_query`: the expected list length, to reserve the
/// chunk's buffers once (growing them copied the lists ~2 times over).
fn chunked_lists(
    queries: &[u32],
    per_query: usize,
    fill: impl Fn(u32, &mut Vec<u32>, &mut Vec<u32>) + Sync,
) -> Vec<(Vec<u32>, Vec<u32>, Vec<u32>)> {
    queries
        .par_chunks(CHUNK)
        .map(|qs| {
            let mut lens = Vec::with_capacity(qs.len());
            let mut nears = Vec::with_capacity(qs.len());
            let mut out = Vec::with_capacity(qs.len() * per_query + 256);
            let mut far = Vec::with_capacity(per_query + 256);
            for &q in qs {
                let begin = out.len();
                far.clear();
                fill(q, &mut out, &mut far);
                nears.push((out.len() - begin) as u32);
                out.extend_from_slice(&far);
                lens.push((out.len() - begin) as u32);
            }
            (lens, nears, out)
        })
        .collect()
}

/// Append the `items` (at `positions`) within r² < `r_near2` of `p` to `near` and those with
/// `r_near2` ≤ r² < `r_max2` to `far`, skipping `skip` (the query itself), in input order.
#[inline]
fn split_by_distance(
    items: &[u32],
    positions: impl Iterator<Item = Vec3>,
    p: Vec3,
    skip: u32,
    radii2: (f64, f64),
    near: &mut Vec<u32>,
    far: &mut Vec<u32>,
) {
    let mut cursor = Cursor::open(near, far, items.len());
    cursor.split(items, positions, p, skip, radii2);
    cursor.close();
}

/// Write position in a near and a far list grown by room for `extra` items each, so that
/// [`Cursor::split`] can write branch-free: every item is written to both lists and the
/// counts advance by the tests, because the near/far/out decision is unpredictable and
/// mispredictions dominated the branchy loop. [`Cursor::close`] trims the unused room.
struct Cursor<'a> {
    near: &'a mut Vec<u32>,
    far: &'a mut Vec<u32>,
    n: usize,
    f: usize,
}

impl<'a> Cursor<'a> {
    fn open(near: &'a mut Vec<u32>, far: &'a mut Vec<u32>, extra: usize) -> Self {
        let (n, f) = (near.len(), far.len());
        near.resize(n + extra, 0);
        far.resize(f + extra, 0);
        Self { near, far, n, f }
    }

    /// Split `items` (at `positions`, at most the room left) by distance from `p`.
    #[inline]
    fn split(
        &mut self,
        items: &[u32],
        positions: impl Iterator<Item = Vec3>,
        p: Vec3,
        skip: u32,
        (r_near2, r_max2): (f64, f64),
    ) {
        let (mut n, mut f) = (self.n, self.f);
        for (&j, q) in items.iter().zip(positions) {
            let d2 = (q - p).norm_squared();
            let other = j != skip;
            self.near[n] = j;
            self.far[f] = j;
            n += usize::from(other & (d2 < r_near2));
            f += usize::from(other & (d2 >= r_near2) & (d2 < r_max2));
        }
        (self.n, self.f) = (n, f);
    }

    fn close(self) {
        self.near.truncate(self.n);
        self.far.truncate(self.f);
    }
}

#[cfg(test)]
mod tests;
