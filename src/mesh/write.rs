//! PLY (binary little endian) and OBJ (text) encoders for [`Mesh`], written atomically.

use super::{Mesh, MeshError};
use crate::io::write_atomic;
use std::fmt::Write as _;
use std::path::Path;

/// Encode as binary little-endian PLY: `float x, y, z` vertices (metres) and
/// `uchar`-counted `int` vertex index lists.
pub fn mesh_to_ply(mesh: &Mesh) -> Vec<u8> {
    let header = format!(
        "ply\nformat binary_little_endian 1.0\ncomment nureru liquid surface, metres\n\
         element vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         element face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.vertices.len(),
        mesh.triangles.len()
    );
    let mut out =
        Vec::with_capacity(header.len() + 12 * mesh.vertices.len() + 13 * mesh.triangles.len());
    out.extend_from_slice(header.as_bytes());
    for v in &mesh.vertices {
        for c in v {
            out.extend_from_slice(&(*c as f32).to_le_bytes());
        }
    }
    for t in &mesh.triangles {
        out.push(3);
        for &i in t {
            out.extend_from_slice(&(i as i32).to_le_bytes());
        }
    }
    out
}

/// Encode as Wavefront OBJ text (vertices in metres, 1-based faces).
pub fn mesh_to_obj(mesh: &Mesh) -> String {
    let mut s = String::with_capacity(40 * (mesh.vertices.len() + mesh.triangles.len()));
    s.push_str("# nureru liquid surface, metres\n");
    for v in &mesh.vertices {
        let _ = writeln!(s, "v {:e} {:e} {:e}", v[0] as f32, v[1] as f32, v[2] as f32);
    }
    for t in &mesh.triangles {
        let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    s
}

fn check_indices(mesh: &Mesh, path: &Path) -> Result<(), MeshError> {
    let n = mesh.vertices.len();
    if n > i32::MAX as usize {
        return Err(MeshError::Input(format!(
            "{}: too many vertices ({n})",
            path.display()
        )));
    }
    if let Some(t) = mesh.triangles.iter().find(|t| t.iter().any(|&i| i >= n)) {
        return Err(MeshError::Input(format!(
            "{}: triangle {t:?} refers past the {n} vertices",
            path.display()
        )));
    }
    Ok(())
}

/// Write `mesh` as binary PLY to `path` (atomically).
pub fn write_ply(mesh: &Mesh, path: &Path) -> Result<(), MeshError> {
    check_indices(mesh, path)?;
    Ok(write_atomic(path, &mesh_to_ply(mesh))?)
}

/// Write `mesh` as OBJ to `path` (atomically).
pub fn write_obj(mesh: &Mesh, path: &Path) -> Result<(), MeshError> {
    check_indices(mesh, path)?;
    Ok(write_atomic(path, mesh_to_obj(mesh).as_bytes())?)
}
