//! Liquid surface meshes reconstructed from particle frames with `splashsurf_lib`.
//!
//! The surface is the iso-surface of an SPH "fill fraction" field: every particle carries the
//! rest volume `(2 r)³` of a cube of edge `2 r` (splashsurf's particle volume), the field is the
//! kernel-weighted sum of these volumes (cubic spline of compact support `smoothing · r`), so
//! it is 1 inside the liquid when `2 r` equals the lattice spacing, and the mesh is its level
//! set at `iso`.
//!
//! Defaults ([`MeshParams::resolve`]), from the particle spacing `l0`:
//!
//! * `radius = l0 / 2`: each MPS particle stands for a cube of side `l0`, and `(2 r)³ = l0³`
//!   is splashsurf's particle volume, so the interior fill is 1.
//! * `iso =` [`boundary_iso`]: the value of the fill field on the faces of the particles'
//!   cubes of a flat lattice body, half a spacing outside its outermost layer, where the
//!   body's volume `N l0³` ends (0.586 for the default smoothing; a plain smoothed indicator
//!   would give 1/2, but splashsurf divides by each particle's SPH density, which inflates
//!   the outer layer; see [`iso`](boundary_iso)).
//! * `smoothing = 4` (compact support `4 r = 2 l0`): wide enough to smooth out the lattice
//!   steps, narrow enough to keep the contact-line corner within about one spacing.
//! * `cube = 0.5` (marching-cubes cell `r / 2 = l0 / 4`).
//!
//! Reconstruction is done in lattice units (positions divided by `l0`) and single precision,
//! then scaled back to metres.

mod iso;
pub mod run;
mod write;

pub use iso::boundary_iso;
pub use run::{FrameSel, mesh_run};
pub use write::{mesh_to_obj, mesh_to_ply, write_obj, write_ply};

use serde::{Deserialize, Serialize};
use splashsurf_lib::nalgebra::Vector3;
use std::collections::HashMap;
use std::path::PathBuf;

/// Errors of the mesh and render modules. Every variant names the path or input concerned.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] crate::io::IoError),
    /// A run directory file is missing or not what nureru writes.
    #[error("invalid run data in '{}': {reason}", path.display())]
    Invalid {
        /// The file or directory concerned.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// Parameters or inputs that cannot give a surface.
    #[error("{0}")]
    Input(String),
    /// splashsurf_lib failed.
    #[error("surface reconstruction failed for {what}: {reason}")]
    Reconstruction {
        /// The frame or data set concerned.
        what: String,
        /// splashsurf's error chain.
        reason: String,
    },
}

/// Overridable reconstruction parameters; `None` takes the default from `l0` (module docs).
/// Deserialises from a scenario `[output.mesh]` table.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MeshParams {
    /// Particle radius in metres (default `l0 / 2`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Kernel compact support radius in multiples of the particle radius (default 4).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smoothing: Option<f64>,
    /// Iso value of splashsurf's fill field (default [`boundary_iso`], 0.586 for the default
    /// smoothing).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub iso: Option<f64>,
    /// Marching-cubes cell edge in multiples of the particle radius (default 0.5).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cube: Option<f64>,
    /// Laplacian smoothing iterations applied to the mesh (default 0: none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smooth_iterations: Option<usize>,
}

/// Reconstruction parameters with every default filled in (lengths in metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolved {
    /// Particle radius.
    pub radius: f64,
    /// Kernel compact support radius.
    pub compact_support: f64,
    /// Iso value (fraction of the rest fill).
    pub iso: f64,
    /// Marching-cubes cell edge.
    pub cube_size: f64,
    /// Laplacian smoothing iterations.
    pub smooth_iterations: usize,
}

/// Largest `smoothing` (compact support in particle radii): 16, four times the default.
pub const MAX_SMOOTHING: f64 = 16.0;
/// Largest particle `radius` in spacings l0 (the default is l0 / 2).
pub const MAX_RADIUS_L0: f64 = 2.0;
/// Most Laplacian smoothing iterations.
pub const MAX_SMOOTH_ITERATIONS: usize = 1000;

impl MeshParams {
    /// Fill in the defaults for particle spacing `l0` and check the values.
    pub fn resolve(&self, l0: f64) -> Result<Resolved, MeshError> {
        if !(l0.is_finite() && l0 > 0.0) {
            return Err(MeshError::Input(format!(
                "particle spacing l0 = {l0} m must be positive"
            )));
        }
        let radius = self.radius.unwrap_or(0.5 * l0);
        let smoothing = self.smoothing.unwrap_or(4.0);
        let cube = self.cube.unwrap_or(0.5);
        let smooth_iterations = self.smooth_iterations.unwrap_or(0);
        // The flag of `nureru mesh` and the key of `[output.mesh]` have the same name.
        let bad = |name: &str, v: f64, rule: &str| {
            MeshError::Input(format!(
                "mesh parameter {name} (--{} or [output.mesh] {name}) = {v} must be {rule}",
                name.replace('_', "-")
            ))
        };
        // Upper bounds first: the work (the iso value's lattice sums, the reconstruction's
        // grid) grows with the compact support in spacings, smoothing · radius / l0.
        if !(radius.is_finite() && radius > 0.0 && radius <= MAX_RADIUS_L0 * l0) {
            return Err(bad(
                "radius",
                radius,
                &format!(
                    "a positive length of at most {MAX_RADIUS_L0} l0 = {:e} m",
                    MAX_RADIUS_L0 * l0
                ),
            ));
        }
        if !(smoothing.is_finite() && smoothing > 1.0 && smoothing <= MAX_SMOOTHING) {
            return Err(bad(
                "smoothing",
                smoothing,
                &format!("above 1 and at most {MAX_SMOOTHING} (times the radius)"),
            ));
        }
        if smooth_iterations > MAX_SMOOTH_ITERATIONS {
            return Err(bad(
                "smooth_iterations",
                smooth_iterations as f64,
                &format!("at most {MAX_SMOOTH_ITERATIONS}"),
            ));
        }
        let iso = self
            .iso
            .unwrap_or_else(|| boundary_iso(smoothing * radius / l0));
        if !(iso.is_finite() && iso > 0.0 && iso < 1.0) {
            return Err(bad("iso", iso, "between 0 and 1"));
        }
        if !(cube.is_finite() && cube >= 0.05 && cube <= smoothing) {
            return Err(bad("cube", cube, "between 0.05 and the smoothing factor"));
        }
        Ok(Resolved {
            radius,
            compact_support: smoothing * radius,
            iso,
            cube_size: cube * radius,
            smooth_iterations,
        })
    }
}

/// A triangle mesh in metres. Triangles are vertex index triples.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as indices into `vertices`.
    pub triangles: Vec<[usize; 3]>,
}

/// Edge sharing statistics of a triangle mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EdgeStats {
    /// Distinct undirected edges.
    pub edges: usize,
    /// Edges used by exactly one triangle (holes in the surface).
    pub boundary: usize,
    /// Edges used by more than two triangles.
    pub non_manifold: usize,
}

impl EdgeStats {
    /// Closed two-manifold edge structure: every edge is shared by exactly two triangles.
    pub fn is_closed(&self) -> bool {
        self.edges > 0 && self.boundary == 0 && self.non_manifold == 0
    }
}

impl Mesh {
    /// Count how many triangles share each undirected edge.
    pub fn edge_stats(&self) -> EdgeStats {
        let mut count: HashMap<(usize, usize), u32> = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        EdgeStats {
            edges: count.len(),
            boundary: count.values().filter(|&&c| c == 1).count(),
            non_manifold: count.values().filter(|&&c| c > 2).count(),
        }
    }

    /// Signed enclosed volume by the divergence theorem (sum of signed tetrahedra from the
    /// origin); positive when the triangles wind counter-clockwise seen from outside.
    pub fn signed_volume(&self) -> f64 {
        // Tetrahedra from the centroid: the same value, less cancellation far from the origin.
        let c = self.centroid();
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, d] = t.map(|i| sub(self.vertices[i], c));
                dot(a, cross(b, d)) / 6.0
            })
            .sum()
    }

    /// Total triangle area.
    pub fn area(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.vertices[i]);
                0.5 * norm(cross(sub(b, a), sub(c, a)))
            })
            .sum()
    }

    /// Mean of the vertices (origin for an empty mesh).
    pub fn centroid(&self) -> [f64; 3] {
        let n = self.vertices.len().max(1) as f64;
        let s = self.vertices.iter().fold([0.0; 3], |s, v| add(s, *v));
        s.map(|x| x / n)
    }

    /// Axis-aligned bounds (min, max); None for an empty mesh.
    pub fn bounds(&self) -> Option<([f64; 3], [f64; 3])> {
        bounds(&self.vertices)
    }

    /// Area-weighted vertex normals (unit, or zero for an isolated vertex).
    pub fn vertex_normals(&self) -> Vec<[f64; 3]> {
        let mut n = vec![[0.0; 3]; self.vertices.len()];
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| self.vertices[i]);
            let fnorm = cross(sub(b, a), sub(c, a));
            for &i in t {
                n[i] = add(n[i], fnorm);
            }
        }
        n.iter()
            .map(|v| {
                let l = norm(*v);
                if l > 0.0 { v.map(|x| x / l) } else { [0.0; 3] }
            })
            .collect()
    }

    /// Laplacian smoothing (splashsurf's `par_laplacian_smoothing_inplace`, uniform weights):
    /// each iteration moves every vertex the fraction `beta` towards its neighbours' mean.
    /// It shrinks convex shapes slightly; a few iterations with `beta = 0.5` remove the
    /// marching-cubes facets.
    pub fn laplacian_smooth(&mut self, iterations: usize, beta: f64) {
        if iterations == 0 || self.vertices.is_empty() {
            return;
        }
        let mut tm = splashsurf_lib::mesh::TriMesh3d::<f64> {
            vertices: self.vertices.iter().map(|v| Vector3::from(*v)).collect(),
            triangles: self.triangles.clone(),
        };
        let conn = vertex_neighbours(self.vertices.len(), &self.triangles);
        let weights = vec![1.0; self.vertices.len()];
        splashsurf_lib::postprocessing::par_laplacian_smoothing_inplace(
            &mut tm, &conn, iterations, beta, &weights,
        );
        self.vertices = tm.vertices.iter().map(|v| [v.x, v.y, v.z]).collect();
    }
}

fn vertex_neighbours(n: usize, triangles: &[[usize; 3]]) -> Vec<Vec<usize>> {
    let mut conn = vec![Vec::new(); n];
    for t in triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            conn[a].push(b);
            conn[b].push(a);
        }
    }
    for c in &mut conn {
        c.sort_unstable();
        c.dedup();
    }
    conn
}

/// Reconstruct the liquid surface of particles at `positions` (metres) with spacing `l0`.
/// `what` names the data in error messages (e.g. the frame path).
pub fn reconstruct(
    positions: &[[f64; 3]],
    l0: f64,
    params: &MeshParams,
    what: &str,
) -> Result<Mesh, MeshError> {
    let p = params.resolve(l0)?;
    if positions.is_empty() {
        return Err(MeshError::Input(format!("{what}: no particles to mesh")));
    }
    if let Some(bad) = positions.iter().find(|x| x.iter().any(|c| !c.is_finite())) {
        return Err(MeshError::Input(format!(
            "{what}: particle position {bad:?} is not finite"
        )));
    }
    // Lattice units from the lower bounds corner keep f32 well conditioned.
    let origin = bounds(positions).map(|(lo, _)| lo).unwrap_or([0.0; 3]);
    let local: Vec<Vector3<f32>> = positions
        .iter()
        .map(|x| Vector3::from(std::array::from_fn(|a| ((x[a] - origin[a]) / l0) as f32)))
        .collect();
    let mut sp = splashsurf_lib::Parameters::<f32>::new(
        (p.radius / l0) as f32,
        (p.compact_support / l0) as f32,
        (p.cube_size / l0) as f32,
    );
    sp.iso_surface_threshold = p.iso as f32;
    let rec = splashsurf_lib::reconstruct_surface::<i64, f32>(&local, &sp).map_err(|e| {
        let chain: Vec<String> =
            std::iter::successors(Some(&e as &dyn std::error::Error), |e| e.source())
                .map(|e| e.to_string())
                .collect();
        MeshError::Reconstruction {
            what: what.to_string(),
            reason: chain.join(": "),
        }
    })?;
    let mut mesh = Mesh {
        vertices: rec
            .mesh
            .vertices
            .iter()
            .map(|v| std::array::from_fn(|a| v[a] as f64 * l0 + origin[a]))
            .collect(),
        triangles: rec.mesh.triangles,
    };
    mesh.laplacian_smooth(p.smooth_iterations, 0.5);
    Ok(mesh)
}

pub(crate) fn bounds(points: &[[f64; 3]]) -> Option<([f64; 3], [f64; 3])> {
    let first = *points.first()?;
    Some(points.iter().fold((first, first), |(lo, hi), p| {
        (
            std::array::from_fn(|a| lo[a].min(p[a])),
            std::array::from_fn(|a| hi[a].max(p[a])),
        )
    }))
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
