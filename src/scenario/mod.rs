//! Scenario files: TOML in SI units → a validated, typed [`Scenario`].
//!
//! Unknown keys, wrong types and impossible values are rejected with the key and the line
//! (see [`error`]). Built-in scenarios are embedded in the binary ([`builtin`]).

pub mod budget;
pub mod builtin;
pub mod error;
mod load;
mod validate;
pub mod wetting;

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

pub use crate::particles::Liquid;
pub use crate::pressure::settings::{GradientForm, PressureParams, Solver};
pub use error::ScenarioError;
pub use wetting::{ResolvedWetting, WettingModel, WettingSpec};

/// A whole scenario file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short name, used for the default output directory.
    pub name: String,
    /// One-line description shown by `nureru scenarios`.
    #[serde(default)]
    pub description: String,
    /// Resolution, time stepping, radii, gravity.
    pub numerics: Numerics,
    /// Pressure Poisson equation and its solver.
    #[serde(default)]
    pub pressure: PressureParams,
    /// Which material the liquid is.
    pub fluid: FluidSpec,
    /// Material table (liquids; solids get surface energies later).
    #[serde(default)]
    pub materials: BTreeMap<String, Material>,
    /// Shapes that make the initial particles.
    pub geometry: Vec<Geometry>,
    /// Simulation box: fluid particles leaving it are removed.
    #[serde(default)]
    pub domain: DomainSpec,
    /// Frames, series and fields written.
    #[serde(default)]
    pub output: OutputSpec,
    /// Run-time measurements.
    #[serde(default)]
    pub measure: MeasureSpec,
    /// Surface tension and wettability model.
    #[serde(default)]
    pub wetting: WettingSpec,
    /// Where the scenario came from (origin, text), to point errors found later at a line.
    #[serde(skip)]
    pub source: Option<(String, String)>,
}

/// `[numerics]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Numerics {
    /// Particle spacing l0 [m].
    pub l0: f64,
    /// Time step [s].
    pub dt: f64,
    /// End time [s] (one of `end_time`, `steps`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end_time: Option<f64>,
    /// Number of steps (one of `end_time`, `steps`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<u64>,
    /// Gradient/divergence radius in l0 (docs/method.md §3: 2.1).
    #[serde(default = "d_re_grad")]
    pub re_grad: f64,
    /// Laplacian radius in l0 (3.1).
    #[serde(default = "d_re_lap")]
    pub re_lap: f64,
    /// Number-density radius in l0 (2.1, docs/method.md §3).
    #[serde(default = "d_re_grad")]
    pub re_nd: f64,
    /// Gravity [m/s²] (docs/method.md §3: (0, 0, -9.81)).
    #[serde(default = "d_gravity")]
    pub gravity: [f64; 3],
    /// Largest admissible Courant number u dt / l0 (docs/method.md §4 step 8: 0.2).
    #[serde(default = "d_courant")]
    pub courant_max: f64,
    /// Velocity scale for the Courant check [m/s]; default from gravity and fluid height.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_scale: Option<f64>,
    /// Run even if dt exceeds a stability limit.
    #[serde(default)]
    pub allow_unstable_dt: bool,
    /// Re-sort fluid particles by cell at a neighbour rebuild once this many steps have
    /// passed since the last sort (0 = never).
    #[serde(default = "d_resort")]
    pub resort_every: u64,
    /// Verlet skin of the neighbour lists [l0]: the cell search lists every pair within
    /// r_max + skin and runs again only when a fluid particle has moved more than half the
    /// skin; each step filters those candidates to the exact radii (0 = search every step).
    #[serde(default = "d_skin")]
    pub neighbour_skin: f64,
    /// A velocity above `blowup_courant · l0 / dt` marks the run as diverged.
    #[serde(default = "d_blowup")]
    pub blowup_courant: f64,
    /// Most particles (fluid + solid) the geometry may make, checked from the shapes'
    /// volumes before anything is built (default [`budget::DEFAULT_MAX_PARTICLES`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_particles: Option<u64>,
}

/// `[fluid]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSpec {
    /// Name in `[materials]` or in the built-in library (`water`).
    pub material: String,
}

/// `[materials.NAME]`.
#[derive(Debug, Clone, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Density [kg/m³] (liquids).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Dynamic viscosity [Pa s] (liquids).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosity: Option<f64>,
    /// Surface tension γ_l [N/m] (liquids).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub surface_tension: Option<f64>,
    /// Kitazaki–Hata components [dispersion, dipole, hydrogen bond] of the surface free
    /// energy [N/m] (eq. 40); solids need them for the wetting models.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub surface_energy: Option<[f64; 3]>,
    /// Where the values come from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
}

/// Optional rotation of a solid about a pivot.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rotation {
    /// Rotation axis (normalised internally).
    pub axis: [f64; 3],
    /// Angle [degrees], right-handed about `axis`.
    pub angle_deg: f64,
    /// Pivot point [m] (default: origin).
    #[serde(default)]
    pub pivot: [f64; 3],
}

/// One `[[geometry]]` entry. Shapes fill points of the global lattice `l0·(i, j, k)`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Geometry {
    /// Fluid block: lattice points with `min ≤ p ≤ max` (particle-centre extents).
    Box {
        /// Lower corner [m].
        min: [f64; 3],
        /// Upper corner [m].
        max: [f64; 3],
    },
    /// Fluid sphere: lattice points with `|p - center| < radius`.
    Sphere {
        /// Centre [m].
        center: [f64; 3],
        /// Radius [m].
        radius: f64,
    },
    /// Fluid ellipsoid: lattice points with `Σ ((p − center)_a / semi_axes_a)² < 1` (axes along
    /// x, y, z), e.g. a drop deformed into its l = 2 mode (`nureru oscillate`).
    Ellipsoid {
        /// Centre [m].
        center: [f64; 3],
        /// Semi-axes along x, y and z [m].
        semi_axes: [f64; 3],
    },
    /// Fluid hemisphere on a plane: `|p - c| < radius` and `p.z ≥ c.z` (docs/method.md §13: 2,222
    /// particles for radius 10 l0 centred on a lattice point).
    Hemisphere {
        /// Centre of the flat face (on the first liquid layer) [m].
        center: [f64; 3],
        /// Radius [m].
        radius: f64,
    },
    /// Fluid spherical cap resting on a plane with a given contact angle.
    Cap {
        /// Centre of the base disc, on the first liquid layer [m].
        base_center: [f64; 3],
        /// Contact angle of the cap [degrees].
        contact_angle_deg: f64,
        /// Sphere radius of the cap [m] (give this or `volume`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        radius: Option<f64>,
        /// Cap volume [m³] (give this or `radius`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        volume: Option<f64>,
    },
    /// Flat plate: top layer at `center.z`, `wall_layers` wall then `dummy_layers` dummy layers.
    Plate {
        /// Centre of the top particle layer [m].
        center: [f64; 3],
        /// Number of particles along x and y.
        count: [u32; 2],
        /// Wall layers (PPE rows).
        #[serde(default = "d_one")]
        wall_layers: u32,
        /// Dummy layers below.
        #[serde(default = "d_three")]
        dummy_layers: u32,
        /// Optional tilt.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rotate: Option<Rotation>,
        /// Prescribed velocity of the whole plate [m/s] (default: at rest): it translates
        /// with it, a moving wall for the liquid (docs/method.md §2.1).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        velocity: Option<[f64; 3]>,
        /// The plate's material (default: `wetting.solid`); only the `adhesion` model wets
        /// each solid by its own material.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        material: Option<String>,
    },
    /// Tank around the inner region `[min, max]` (particle-centre extents of the fluid space).
    Tank {
        /// Inner lower corner [m].
        min: [f64; 3],
        /// Inner upper corner [m].
        max: [f64; 3],
        /// Wall layers.
        #[serde(default = "d_one")]
        wall_layers: u32,
        /// Dummy layers outside the wall layers.
        #[serde(default = "d_three")]
        dummy_layers: u32,
        /// Closed lid on top.
        #[serde(default)]
        closed: bool,
        /// Optional tilt.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        rotate: Option<Rotation>,
        /// Prescribed velocity of the whole tank [m/s] (default: at rest): it translates
        /// with it, a moving wall for the liquid (docs/method.md §2.1).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        velocity: Option<[f64; 3]>,
        /// The tank's material (default: `wetting.solid`), as for a plate.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        material: Option<String>,
    },
}

impl Geometry {
    /// The prescribed velocity of a solid shape [m/s] (zero for fluid shapes and solids at
    /// rest).
    pub fn velocity(&self) -> [f64; 3] {
        match self {
            Geometry::Plate { velocity, .. } | Geometry::Tank { velocity, .. } => {
                velocity.unwrap_or([0.0; 3])
            }
            _ => [0.0; 3],
        }
    }

    /// The material a solid shape names (None for fluid shapes and solids without one).
    pub fn material(&self) -> Option<&str> {
        match self {
            Geometry::Plate { material, .. } | Geometry::Tank { material, .. } => {
                material.as_deref()
            }
            _ => None,
        }
    }
}

/// `[domain]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DomainSpec {
    /// Lower corner [m] (default: particle bounding box − margin).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min: Option<[f64; 3]>,
    /// Upper corner [m] (default: particle bounding box + margin).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max: Option<[f64; 3]>,
    /// Margin around the particle bounding box, in l0.
    pub margin: f64,
}

/// `[output]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutputSpec {
    /// Simulated time between frames [s] (0 = only first and last frame).
    pub frame_interval: f64,
    /// A series.csv row every this many steps.
    pub series_every: u64,
    /// Per-particle fields in frames.
    pub fields: Vec<String>,
    /// zlib level of the frames: 0 = uncompressed (default, the fastest write), 1–9 =
    /// compressed, smaller and slower ([`crate::io::vtu::DEFAULT_ZLIB_LEVEL`] tells by how much).
    pub zlib_level: u32,
    /// `[output.mesh]`: reconstruct the liquid surface of every frame during the run into
    /// `meshes/fluid_NNNNNN.{ply,obj}` (an empty table takes every default from l0).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh: Option<crate::mesh::MeshParams>,
}

/// `[measure]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeasureSpec {
    /// Record the surge-front position (largest x of the liquid, + l0/2) in series.csv.
    pub surge_front: bool,
    /// Record the drop's contact angle (θ/2, cap fit, volume; horizontal plate) in series.csv.
    pub contact_angle: bool,
    /// Stop the run at equilibrium (needs `contact_angle`): the means of the kinetic energy
    /// and of the θ/2 angle over two consecutive windows agree within the tolerances.
    pub equilibrium: bool,
    /// Length of one averaging window [s].
    pub equilibrium_window: f64,
    /// Largest change of the window-mean θ/2 angle [degrees].
    pub equilibrium_angle_tol: f64,
    /// Largest relative change of the window-mean kinetic energy.
    pub equilibrium_energy_tol: f64,
    /// Never stop before this simulated time [s].
    pub equilibrium_min_time: f64,
}

impl Default for MeasureSpec {
    fn default() -> Self {
        Self {
            surge_front: false,
            contact_angle: false,
            equilibrium: false,
            equilibrium_window: 0.02,
            equilibrium_angle_tol: 1.0,
            equilibrium_energy_tol: 0.25,
            equilibrium_min_time: 0.05,
        }
    }
}

/// Per-particle fields a frame may contain.
pub const FIELD_NAMES: &[&str] = &[
    "velocity",
    "pressure",
    "number_density",
    "free_surface",
    "kind",
    "id",
    "wetting_class",
    "alpha_ratio",
    "surface_acceleration",
];

fn d_re_grad() -> f64 {
    2.1
}
fn d_re_lap() -> f64 {
    3.1
}
fn d_gravity() -> [f64; 3] {
    [0.0, 0.0, -9.81]
}
fn d_courant() -> f64 {
    0.2
}
fn d_resort() -> u64 {
    20
}
fn d_skin() -> f64 {
    0.4
}
fn d_blowup() -> f64 {
    1.0
}
fn d_one() -> u32 {
    1
}
fn d_three() -> u32 {
    3
}

impl Default for DomainSpec {
    fn default() -> Self {
        Self {
            min: None,
            max: None,
            margin: 10.0,
        }
    }
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self {
            frame_interval: 0.0,
            series_every: 10,
            fields: FIELD_NAMES.iter().map(|s| s.to_string()).collect(),
            zlib_level: crate::io::vtu::DEFAULT_ZLIB_LEVEL,
            mesh: None,
        }
    }
}
