//! Struct-of-arrays particle store (docs/method.md §2).
//!
//! Fluid particles occupy indices `0..n_fluid`, solid particles (wall, dummy) the rest. Solids
//! are static in this version; fluid particles are re-sorted by cell for memory locality and
//! removed when they leave the domain, which only changes the fluid part.

use nalgebra::Vector3;

/// 3-vector of f64 used everywhere in the physics.
pub type Vec3 = Vector3<f64>;

/// Particle kind (docs/method.md §2, the table of kinds). All per-kind behaviour is decided here.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Kind {
    /// Liquid particle: moves, has a PPE row.
    Fluid,
    /// Wall particle: fixed, has a PPE row, takes part in pressure gradient and viscosity.
    Wall,
    /// Dummy wall particle: fixed, enters only the number-density (and solid potential) sums.
    Dummy,
}

impl Kind {
    /// Carries a pressure (PPE row, pressure-gradient and viscous neighbour), docs/method.md §2.
    #[inline]
    pub fn carries_pressure(self) -> bool {
        matches!(self, Kind::Fluid | Kind::Wall)
    }
    /// Part of the solid (wall or dummy).
    #[inline]
    pub fn is_solid(self) -> bool {
        matches!(self, Kind::Wall | Kind::Dummy)
    }
    /// Integer code written to frames: 0 fluid, 1 wall, 2 dummy.
    pub fn code(self) -> i32 {
        match self {
            Kind::Fluid => 0,
            Kind::Wall => 1,
            Kind::Dummy => 2,
        }
    }
    /// Name used in summaries and errors.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Fluid => "fluid",
            Kind::Wall => "wall",
            Kind::Dummy => "dummy",
        }
    }
}

/// All particles of a simulation.
#[derive(Debug, Clone, Default)]
pub struct Particles {
    /// Positions [m].
    pub pos: Vec<Vec3>,
    /// Velocities [m/s] (solids: prescribed, 0 for fixed walls).
    pub vel: Vec<Vec3>,
    /// Pressure [Pa] (dummy: always 0).
    pub press: Vec<f64>,
    /// Kind of each particle.
    pub kind: Vec<Kind>,
    /// Persistent identifier (initial index), survives re-sorting and removal.
    pub id: Vec<u32>,
    n_fluid: usize,
}

impl Particles {
    /// Build from fluid and solid positions; fluid first, solids after.
    pub fn new(fluid: &[Vec3], solid: &[(Vec3, Kind)]) -> Self {
        let n = fluid.len() + solid.len();
        let mut p = Particles {
            pos: Vec::with_capacity(n),
            vel: vec![Vec3::zeros(); n],
            press: vec![0.0; n],
            kind: Vec::with_capacity(n),
            id: (0..n as u32).collect(),
            n_fluid: fluid.len(),
        };
        p.pos.extend_from_slice(fluid);
        p.kind.extend(std::iter::repeat_n(Kind::Fluid, fluid.len()));
        for (x, k) in solid {
            debug_assert!(k.is_solid());
            p.pos.push(*x);
            p.kind.push(*k);
        }
        p
    }

    /// Total number of particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }
    /// True when there are no particles at all.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
    /// Number of fluid particles (they are `0..n_fluid()`).
    pub fn n_fluid(&self) -> usize {
        self.n_fluid
    }
    /// Number of particles of a kind.
    pub fn count(&self, kind: Kind) -> usize {
        self.kind.iter().filter(|&&k| k == kind).count()
    }

    /// Apply a permutation to the fluid part: new fluid slot `s` takes old particle `perm[s]`.
    pub fn permute_fluid(&mut self, perm: &[u32]) {
        debug_assert_eq!(perm.len(), self.n_fluid);
        fn apply<T: Copy>(v: &mut [T], perm: &[u32]) {
            let old: Vec<T> = v[..perm.len()].to_vec();
            for (s, &o) in perm.iter().enumerate() {
                v[s] = old[o as usize];
            }
        }
        apply(&mut self.pos, perm);
        apply(&mut self.vel, perm);
        apply(&mut self.press, perm);
        apply(&mut self.id, perm);
    }

    /// Apply a permutation to all particles; it must keep fluid before solids.
    pub fn permute_all(&mut self, perm: &[u32]) {
        debug_assert_eq!(perm.len(), self.len());
        let take = |k: usize| perm[k] as usize;
        self.pos = (0..perm.len()).map(|k| self.pos[take(k)]).collect();
        self.vel = (0..perm.len()).map(|k| self.vel[take(k)]).collect();
        self.press = (0..perm.len()).map(|k| self.press[take(k)]).collect();
        self.kind = (0..perm.len()).map(|k| self.kind[take(k)]).collect();
        self.id = (0..perm.len()).map(|k| self.id[take(k)]).collect();
    }

    /// Remove the fluid particles whose flag is set; returns how many were removed.
    pub fn remove_fluid(&mut self, remove: &[bool]) -> usize {
        let nf = self.n_fluid;
        let keep: Vec<usize> = (0..self.len()).filter(|&i| i >= nf || !remove[i]).collect();
        let removed = self.len() - keep.len();
        if removed == 0 {
            return 0;
        }
        self.pos = keep.iter().map(|&i| self.pos[i]).collect();
        self.vel = keep.iter().map(|&i| self.vel[i]).collect();
        self.press = keep.iter().map(|&i| self.press[i]).collect();
        self.kind = keep.iter().map(|&i| self.kind[i]).collect();
        self.id = keep.iter().map(|&i| self.id[i]).collect();
        self.n_fluid -= removed;
        removed
    }
}

/// Liquid properties resolved from `[fluid]` and the material tables.
#[derive(Debug, Clone, Copy)]
pub struct Liquid {
    /// Density ρ [kg/m³].
    pub density: f64,
    /// Dynamic viscosity μ [Pa s].
    pub viscosity: f64,
    /// Surface tension γ_l [N/m] (NaN when not given).
    pub surface_tension: f64,
}
