//! Free-surface particles for surface tension and the wetting classification,
//! docs/method.md §11.3 (eq. 23, eigenvalue test of eqs. 24–27, Marrone umbrella) (the paper's Fig. 2):
//! target / inner / outer / bulk. Evaluated explicitly at r^k (docs/method.md §4 steps 2a–2c).
//!
//! Everything a wetting model needs per liquid particle comes out of one pass over the
//! 3.1 l0 list: the cohesive sums S_l (liquid) and S_w (solid) of (I4), the wall normal of
//! (I7), and the wall-neighbour and pinning flags.

use super::kondo2007::g;
use crate::free_surface::marrone2010;
use crate::kernel::{LatticeConstants, weight};
use crate::operators::{Among, Cloud, min_eigenvalue, moment_matrix};
use crate::particles::{Kind, Vec3};
use rayon::prelude::*;

/// Wetting class of a liquid particle (docs/method.md §11.3). The codes are written to the frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WetClass {
    /// Neither free surface nor near a wall: no surface force.
    #[default]
    Bulk = 0,
    /// Free surface and wall neighbour (red in Fig. 2): adhesion + spreading.
    Target = 1,
    /// Wall neighbour below the surface (black): no surface force, velocity of the wall.
    Inner = 2,
    /// Free surface away from walls (green): plain Ishii–Sugii with F = F^l.
    Outer = 3,
}

impl WetClass {
    /// Integer code for the frames (0 bulk, 1 target, 2 inner, 3 outer).
    pub fn code(self) -> i32 {
        self as i32
    }

    /// Whether the particle is on the liquid–gas interface.
    pub fn is_surface(self) -> bool {
        matches!(self, WetClass::Target | WetClass::Outer)
    }
}

/// Parameters of the detection and classification (lengths in metres).
#[derive(Debug, Clone, Copy)]
pub struct Classifier {
    /// Particle spacing l0.
    pub l0: f64,
    /// Potential radius r_e^st (3.1 l0).
    pub re_st: f64,
    /// |F^l|^flat / C^l = α0 [m²] on the lattice (docs/method.md §11.3, computed, not hard-coded).
    pub alpha0: f64,
    /// η of eq. (23) (0.2).
    pub eta: f64,
    /// β1, β2 of the eigenvalue test (0.2, 0.8; docs/method.md §11.3).
    pub beta1: f64,
    /// See `beta1`.
    pub beta2: f64,
    /// Marrone scan radius h (1.05 l0, A19).
    pub marrone_h: f64,
    /// Wall-neighbour radius r_wn (3.1 l0, A11).
    pub r_wn: f64,
    /// Pinning radius r_pin of inner particles (A12); 0 disables pinning.
    pub r_pin: f64,
}

/// What the classification pass finds for one liquid particle.
#[derive(Debug, Clone, Copy, Default)]
pub struct Local {
    /// S_l = Σ_{liquid j} g(r_ij) e_ij within r_e^st [m²] (I4).
    pub s_l: Vec3,
    /// S_w = Σ_{solid j} g(r_ij) e_ij within r_e^st [m²].
    pub s_w: Vec3,
    /// Unit wall normal of (I7), pointing from the solid to the particle (zero without solid).
    pub n_wall: Vec3,
    /// Class of §7.2.
    pub class: WetClass,
    /// Inner particle within r_pin of a solid: velocity set to the wall's (V-pred).
    pub pinned: bool,
}

impl Local {
    /// α/α0 = |F^l| / |F^l|^flat of eqs. (23), (39).
    pub fn alpha_ratio(&self, alpha0: f64) -> f64 {
        self.s_l.norm() / alpha0
    }

    /// n^in = F^l/|F^l| (eq. 23), pointing into the liquid; zero when S_l vanishes.
    pub fn n_in(&self) -> Vec3 {
        let n = self.s_l.norm();
        if n > 0.0 { self.s_l / n } else { Vec3::zeros() }
    }
}

impl Classifier {
    /// Classify liquid particle i from its neighbours within r_e^st (`all`, any kind) and
    /// within the gradient radius (`near`, for M_i and Marrone with `grad`).
    pub fn local(
        &self,
        i: usize,
        all: &[u32],
        near: &[u32],
        c: &Cloud,
        grad: &LatticeConstants,
    ) -> Local {
        let p = c.pos[i];
        let (mut s_l, mut s_w, mut v_w) = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        let (mut wall_nbr, mut pin) = (false, false);
        for &j in all {
            let j = j as usize;
            let r = c.pos[j] - p;
            let d = r.norm();
            if d > self.re_st || d == 0.0 {
                continue;
            }
            // One division (a vector over a scalar divides each component).
            let e = r * (1.0 / d);
            if c.kind[j] == Kind::Fluid {
                s_l += e * g(d, self.l0, self.re_st);
            } else {
                s_w += e * g(d, self.l0, self.re_st);
                v_w -= e * weight(d, self.re_st);
                wall_nbr |= d <= self.r_wn;
                pin |= d <= self.r_pin;
            }
        }
        let fs = self.is_free_surface(i, s_l.norm() / self.alpha0, near, c, grad);
        let class = match (fs, wall_nbr) {
            (true, true) => WetClass::Target,
            (false, true) => WetClass::Inner,
            (true, false) => WetClass::Outer,
            (false, false) => WetClass::Bulk,
        };
        let vn = v_w.norm();
        Local {
            s_l,
            s_w,
            n_wall: if vn > 0.0 { v_w / vn } else { Vec3::zeros() },
            class,
            pinned: class == WetClass::Inner && pin,
        }
    }

    /// The paper's algorithm of §7.1.2: eq. (23) screen, then λ_min of M_i (all particles,
    /// 2.1 l0, A18), then Marrone's umbrella (all particles, A19) in the band β1 < λ < β2.
    fn is_free_surface(
        &self,
        i: usize,
        ratio: f64,
        near: &[u32],
        c: &Cloud,
        grad: &LatticeConstants,
    ) -> bool {
        if ratio < self.eta {
            return false;
        }
        let m = moment_matrix(i, near, c, Among::All, grad);
        let lambda = min_eigenvalue(&m);
        if lambda <= self.beta1 {
            true
        } else if lambda >= self.beta2 {
            false
        } else {
            let scan = (self.marrone_h, Among::All);
            marrone2010::is_surface_with_moments(&m, i, near, c, grad, scan)
        }
    }

    /// Classify every liquid particle `0..n_fluid`; `all(i)` / `near(i)` give its lists.
    pub fn classify_all<'a>(
        &self,
        n_fluid: usize,
        all: impl Fn(usize) -> &'a [u32] + Sync,
        near: impl Fn(usize) -> &'a [u32] + Sync,
        c: &Cloud,
        grad: &LatticeConstants,
    ) -> Vec<Local> {
        (0..n_fluid)
            .into_par_iter()
            .map(|i| self.local(i, all(i), near(i), c, grad))
            .collect()
    }
}

/// Neighbours of each of the first `n_query` points among all of `pos` within `re` (≤, self
/// excluded), by brute force, O(n_query · pos.len()): for the static lattice clouds of the
/// calibration and the diagnostics, not for runs.
pub fn brute_force_lists(pos: &[Vec3], n_query: usize, re: f64) -> Vec<Vec<u32>> {
    (0..n_query)
        .into_par_iter()
        .map(|i| {
            (0..pos.len() as u32)
                .filter(|&j| j as usize != i && (pos[j as usize] - pos[i]).norm() <= re)
                .collect()
        })
        .collect()
}
