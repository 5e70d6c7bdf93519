//! Physics models plugged into the time step through small traits (DESIGN.md).
//!
//! The surface-tension / wetting models (Kondo 2007 potential, Ishii–Sugii 2012, the
//! proposed `natsume` wetting) implement [`SurfaceForce`] and are added to the step's
//! surface-tension stage (docs/method.md §4 step 2).

pub mod kitazaki_hata1972;
pub mod surface_tension;

use crate::kernel::Radii;
use crate::neighbors::NeighborLists;
use crate::operators::Cloud;
use crate::particles::Vec3;

/// What a surface-force model sees at the start of a step (positions r^k).
pub struct SurfaceContext<'a> {
    /// All particles.
    pub cloud: Cloud<'a>,
    /// Velocities.
    pub vel: &'a [Vec3],
    /// Neighbour lists; fluid particle i is query slot i.
    pub nl: &'a NeighborLists,
    /// Radii and lattice constants.
    pub radii: &'a Radii,
    /// Number of fluid particles.
    pub n_fluid: usize,
    /// Liquid density [kg/m³].
    pub rho: f64,
    /// Persistent id of every particle (per-particle material tables are indexed by it).
    pub id: &'a [u32],
}

/// A force per unit volume on liquid particles, evaluated explicitly at r^k (docs/method.md §4).
pub trait SurfaceForce: Send + Sync {
    /// Add the acceleration F^surf_i / ρ of every fluid particle i to `acc[i]`.
    fn accumulate(&self, ctx: &SurfaceContext, acc: &mut [Vec3]) -> SurfaceReport;
    /// The surface energy the model implies [J] (relative to the bulk), for models that
    /// derive from one; None otherwise.
    fn energy(&self, _ctx: &SurfaceContext) -> Option<f64> {
        None
    }
    /// The force [N] the liquid exerts through the model on each particle (zero on liquid
    /// particles), for models whose liquid–solid forces are pair forces; None otherwise.
    fn solid_reaction(&self, _ctx: &SurfaceContext) -> Option<Vec<Vec3>> {
        None
    }
}

/// What a surface-force model found this step, per fluid particle (empty vectors when the
/// model does not classify).
#[derive(Debug, Clone, Default)]
pub struct SurfaceReport {
    /// Wetting class (docs/method.md §11.3).
    pub class: Vec<surface_tension::classify::WetClass>,
    /// α/α0 = |F^l|/|F^l|^flat (eqs. 23, 39).
    pub alpha_ratio: Vec<f64>,
    /// Inner particles whose predicted velocity is the wall's (V-pred, docs/method.md §11.3).
    pub pinned: Vec<bool>,
    /// Particles whose `<sin φ>` of eq. (37) was clamped.
    pub clamped: usize,
    /// F^surf_i/ρ of every fluid particle, summed over the models [m/s²] (filled by the
    /// time step; the predictor adds it and the frames write it).
    pub accel: Vec<Vec3>,
}
