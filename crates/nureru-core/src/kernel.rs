//! Weight function (eq. 4) and the lattice constants n0, λ (docs/method.md §3).
//!
//! Every MPS sum is normalised by constants of a perfect cubic lattice of spacing l0, computed
//! once per influence radius. They are computed here by summing over the lattice rather than
//! hard-coded, so a different radius or lattice gives consistent values.

/// Tamai–Koshizuka weight, eq. (4): `w(r) = (r/re - 1)^2` for `r <= re`, else 0.
///
/// Finite at `r = 0` (`w(0) = 1`), unlike the original MPS weight `re/r - 1`.
///
/// Written `r · (1/re)`: inlined into a pair loop, `1/re` is computed once outside it, and
/// the loop's divider is left to the square root of the distance (a division per pair was
/// ~6 % of a step of the paper's drop).
#[inline]
pub fn weight(r: f64, re: f64) -> f64 {
    if r < re {
        let q = r * (1.0 / re) - 1.0;
        q * q
    } else {
        0.0
    }
}

/// Constants of a perfect simple-cubic lattice for one influence radius (self excluded).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LatticeConstants {
    /// Influence radius in metres.
    pub re: f64,
    /// Reference number density n0 = Σ_j w(r_ij) on the lattice (docs/method.md §3).
    pub n0: f64,
    /// Laplacian constant λ = Σ w r² / Σ w (docs/method.md §3), in m².
    pub lambda: f64,
    /// Number of lattice neighbours inside the radius.
    pub neighbours: usize,
}

impl LatticeConstants {
    /// Sum over the cubic lattice of spacing `l0` around one particle, radius `re`.
    pub fn compute(l0: f64, re: f64) -> Self {
        let k = (re / l0).ceil() as i64 + 1;
        let (mut n0, mut wr2, mut count) = (0.0, 0.0, 0usize);
        for i in -k..=k {
            for j in -k..=k {
                for m in -k..=k {
                    if i == 0 && j == 0 && m == 0 {
                        continue;
                    }
                    let r2 = ((i * i + j * j + m * m) as f64) * l0 * l0;
                    let w = weight(r2.sqrt(), re);
                    if w > 0.0 {
                        n0 += w;
                        wr2 += w * r2;
                        count += 1;
                    }
                }
            }
        }
        Self {
            re,
            n0,
            lambda: wr2 / n0,
            neighbours: count,
        }
    }
}

/// The three radii of the method (docs/method.md §3) with their lattice constants.
#[derive(Debug, Clone, Copy)]
pub struct Radii {
    /// Particle spacing l0 [m].
    pub l0: f64,
    /// Gradient / divergence radius (2.1 l0), with constants.
    pub grad: LatticeConstants,
    /// Laplacian (viscosity, PPE) radius (3.1 l0), with constants.
    pub lap: LatticeConstants,
    /// Number-density radius (2.1 l0, a reading: docs/method.md §3), with constants.
    pub nd: LatticeConstants,
}

impl Radii {
    /// Radii given as multiples of l0.
    pub fn new(l0: f64, re_grad: f64, re_lap: f64, re_nd: f64) -> Self {
        Self {
            l0,
            grad: LatticeConstants::compute(l0, re_grad * l0),
            lap: LatticeConstants::compute(l0, re_lap * l0),
            nd: LatticeConstants::compute(l0, re_nd * l0),
        }
    }

    /// The largest radius: neighbour lists are built for it.
    pub fn max(&self) -> f64 {
        self.grad.re.max(self.lap.re).max(self.nd.re)
    }

    /// The radius that splits a neighbour list into a "near" and a "far" part.
    pub fn near(&self) -> f64 {
        self.grad.re.max(self.nd.re)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weight_values_match_method_4_1() {
        assert!((weight(1.0, 2.1) - 0.274376).abs() < 1e-6);
        assert!((weight(1.0, 3.1) - 0.458897).abs() < 1e-6);
        assert_eq!(weight(0.0, 2.1), 1.0);
        assert_eq!(weight(2.1, 2.1), 0.0);
        assert_eq!(weight(5.0, 2.1), 0.0);
    }

    #[test]
    fn lattice_constants_match_method_12_2() {
        let l0 = 1e-4;
        let g = LatticeConstants::compute(l0, 2.1 * l0);
        assert_eq!(g.neighbours, 32);
        assert!((g.n0 - 3.185199).abs() < 1e-6, "n0(2.1) = {}", g.n0);
        let l = LatticeConstants::compute(l0, 3.1 * l0);
        assert_eq!(l.neighbours, 122);
        assert!((l.n0 - 11.659399).abs() < 1e-6, "n0(3.1) = {}", l.n0);
        assert!(
            (l.lambda / (l0 * l0) - 2.935353).abs() < 1e-6,
            "λ = {}",
            l.lambda
        );
    }
}
