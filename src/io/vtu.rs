//! ParaView particle frames as VTK XML `UnstructuredGrid` files (`.vtu`).
//!
//! Each frame holds the particle positions as `Float64` points, one `Vertex`
//! cell per point (so ParaView shows the particles without a glyph filter),
//! and any number of named point-data arrays: `Float64` scalars, `Float64`
//! 3-vectors and `Int32` scalars. The file is produced by vtkio's XML writer
//! with base64 binary data arrays, zlib-compressed, little endian, `UInt64`
//! headers (VTK XML file version 1.0), which ParaView and VTK read natively.
//!
//! Files are written to a temporary sibling and renamed into place, so a
//! crash never leaves a truncated frame.

use std::collections::BTreeMap;
use std::collections::BTreeSet;
use std::fs::File;
use std::io::BufReader;
use std::path::Path;

use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataArray, DataSet, ElementType, IOBuffer,
    Piece, UnstructuredGridPiece, Version, VertexNumbers, Vtk,
};
use vtkio::xml::Compressor;

use super::{IoError, write_atomic};

/// zlib level used by [`write_vtu`] and by the frames of a run (`output.zlib_level`):
/// 0, uncompressed base64 binary.
///
/// vtkio feeds its zlib encoder one value at a time, so compression costs far more than
/// zlib itself does: a frame of 2,222 particles with six fields took 3.0 ms uncompressed
/// against 20.8 ms at level 1 and 28.3 ms at level 6, and one of 50,000 particles 44 ms
/// against 466 ms and 702 ms (medians of five writes, 2026-12-21; `cargo bench --bench step
/// -- frames` times the first case). Level 1 made the files 1.57× (2,222) and 1.60× (50,000)
/// smaller, level 6 1.66× and 1.68×. The cell arrays shrink to almost nothing at any level,
/// while floating-point particle data compress little at any level, so the files gain little
/// for a write 4.5–10.6× slower at level 1.
pub const DEFAULT_ZLIB_LEVEL: u32 = 0;

/// The values of one point-data array, borrowed from the caller.
#[derive(Debug, Clone, Copy)]
pub enum FieldData<'a> {
    /// One `f64` per point (written as a `Float64` array with 1 component).
    Scalar(&'a [f64]),
    /// One 3-vector per point (written as a `Float64` array with 3 components).
    Vector(&'a [[f64; 3]]),
    /// One `i32` per point (written as an `Int32` array with 1 component).
    Int(&'a [i32]),
}

impl FieldData<'_> {
    /// Number of points (tuples) this array covers.
    fn len(&self) -> usize {
        match self {
            FieldData::Scalar(v) => v.len(),
            FieldData::Vector(v) => v.len(),
            FieldData::Int(v) => v.len(),
        }
    }
}

/// A named point-data array to write into a frame.
#[derive(Debug, Clone, Copy)]
pub struct Field<'a> {
    /// Array name as shown in ParaView; must be non-empty and unique in a frame.
    pub name: &'a str,
    /// The values, one entry per point.
    pub data: FieldData<'a>,
}

/// Contents of a `.vtu` file as read back by [`read_vtu`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VtuData {
    /// Point coordinates.
    pub points: Vec<[f64; 3]>,
    /// Floating-point point arrays with one component, by name.
    pub scalars: BTreeMap<String, Vec<f64>>,
    /// Floating-point point arrays with three components, by name.
    pub vectors: BTreeMap<String, Vec<[f64; 3]>>,
    /// Integer point arrays with one component, by name (converted to `i32`).
    pub ints: BTreeMap<String, Vec<i32>>,
}

/// Write an XML UnstructuredGrid (`.vtu`) with one Vertex cell per point and
/// the given fields as point data, at zlib level [`DEFAULT_ZLIB_LEVEL`] (uncompressed).
///
/// Every field must have exactly `points.len()` entries and a non-empty name
/// that is unique among `fields`; otherwise an error is returned and nothing is
/// written. An empty point set produces a valid, empty grid. The file appears
/// atomically (temporary sibling + rename).
pub fn write_vtu(path: &Path, points: &[[f64; 3]], fields: &[Field]) -> Result<(), IoError> {
    write_vtu_with_level(path, points, fields, DEFAULT_ZLIB_LEVEL)
}

/// As [`write_vtu`], with an explicit zlib level: 0 writes uncompressed
/// base64 binary (fastest, largest files), 1 to 9 trade speed for size.
/// Levels above 9 are treated as 9.
pub fn write_vtu_with_level(
    path: &Path,
    points: &[[f64; 3]],
    fields: &[Field],
    zlib_level: u32,
) -> Result<(), IoError> {
    let n = points.len();
    validate_fields(path, n, fields)?;
    if u32::try_from(n).is_err() {
        return Err(invalid(
            path,
            format!("{n} points exceed the 2^32 points a vtkio piece can hold"),
        ));
    }

    let flat_points: Vec<f64> = points.iter().flatten().copied().collect();
    let point_data = fields.iter().map(field_attribute).collect();
    let piece = UnstructuredGridPiece {
        points: IOBuffer::F64(flat_points),
        cells: Cells {
            cell_verts: VertexNumbers::XML {
                connectivity: (0..n as u64).collect(),
                offsets: (1..=n as u64).collect(),
            },
            types: vec![CellType::Vertex; n],
        },
        data: Attributes {
            point: point_data,
            cell: Vec::new(),
        },
    };
    let vtk = Vtk {
        version: Version::Auto,
        title: String::new(),
        byte_order: ByteOrder::LittleEndian,
        data: DataSet::inline(piece),
        file_path: None,
    };
    let level = zlib_level.min(9);
    let compressor = if level == 0 {
        Compressor::None
    } else {
        Compressor::ZLib
    };
    let xml = vtk
        .try_into_xml_format(compressor, level)
        .map_err(|e| vtk_error(path, vtkio::Error::XML(e)))?;

    // Serialised to memory first: written straight to the file, a full disk surfaced as
    // vtkio's "an error occurred when formatting an argument" instead of the OS error.
    let mut bytes = Vec::new();
    xml.write(&mut bytes)
        .map_err(|e| vtk_error(path, e.into()))?;
    if n > 0 {
        return write_atomic(path, &bytes);
    }
    // vtkio omits NumberOfPoints/NumberOfCells when they are zero, but VTK
    // (and so ParaView) refuses a Piece without them: add the attributes.
    let text =
        String::from_utf8(bytes).map_err(|_| invalid(path, "vtkio produced non-UTF-8 XML"))?;
    const BARE: &str = "<Piece>";
    if !text.contains(BARE) {
        return Err(invalid(path, "unexpected vtkio output for an empty piece"));
    }
    let text = text.replacen(BARE, "<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\">", 1);
    write_atomic(path, text.as_bytes())
}

/// Check lengths and names of `fields` against `n` points.
fn validate_fields(path: &Path, n: usize, fields: &[Field]) -> Result<(), IoError> {
    let mut seen = BTreeSet::new();
    for field in fields {
        if field.name.is_empty() {
            return Err(IoError::FieldName {
                path: path.to_path_buf(),
                name: String::new(),
                reason: "field names must not be empty",
            });
        }
        if !seen.insert(field.name) {
            return Err(IoError::FieldName {
                path: path.to_path_buf(),
                name: field.name.to_string(),
                reason: "two fields have this name",
            });
        }
        let actual = field.data.len();
        if actual != n {
            return Err(IoError::FieldLength {
                path: path.to_path_buf(),
                name: field.name.to_string(),
                expected: n,
                actual,
            });
        }
    }
    Ok(())
}

/// Convert one borrowed field into an owned vtkio point attribute.
fn field_attribute(field: &Field) -> Attribute {
    let (elem, data) = match field.data {
        FieldData::Scalar(v) => (ElementType::Generic(1), IOBuffer::F64(v.to_vec())),
        FieldData::Vector(v) => (
            ElementType::Generic(3),
            IOBuffer::F64(v.iter().flatten().copied().collect()),
        ),
        FieldData::Int(v) => (ElementType::Generic(1), IOBuffer::I32(v.to_vec())),
    };
    Attribute::DataArray(DataArray {
        name: field.name.to_string(),
        elem,
        data,
    })
}

/// Wrap a vtkio error with the path it concerns.
fn vtk_error(path: &Path, source: vtkio::Error) -> IoError {
    IoError::Vtk {
        path: path.to_path_buf(),
        source,
    }
}

/// An [`IoError::InvalidData`] for `path`.
fn invalid(path: &Path, reason: impl Into<String>) -> IoError {
    IoError::InvalidData {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

/// Read a `.vtu` file back (for tests and tools): its points and its named
/// one-component float arrays (`scalars`), three-component float arrays
/// (`vectors`) and one-component integer arrays (`ints`).
///
/// The file must hold an UnstructuredGrid with exactly one inline piece, as
/// [`write_vtu`] produces. Arrays of other shapes are skipped; arrays whose
/// length does not match the number of points are an error.
pub fn read_vtu(path: &Path) -> Result<VtuData, IoError> {
    let file = File::open(path).map_err(|e| IoError::io("open", path, e))?;
    let vtk = Vtk::parse_xml(BufReader::new(file)).map_err(|e| vtk_error(path, e))?;
    let pieces = match vtk.data {
        DataSet::UnstructuredGrid { pieces, .. } => pieces,
        _ => return Err(invalid(path, "not an UnstructuredGrid file")),
    };
    let [piece] = <[Piece<UnstructuredGridPiece>; 1]>::try_from(pieces)
        .map_err(|p| invalid(path, format!("expected 1 piece, found {}", p.len())))?;
    let piece = match piece {
        Piece::Inline(piece) => *piece,
        _ => return Err(invalid(path, "piece is not stored inline")),
    };

    let flat = piece
        .points
        .cast_into::<f64>()
        .ok_or_else(|| invalid(path, "points cannot be read as floating point"))?;
    if flat.len() % 3 != 0 {
        return Err(invalid(path, "point coordinates are not a multiple of 3"));
    }
    let points = triples(&flat);
    let n = points.len();

    let mut out = VtuData {
        points,
        ..VtuData::default()
    };
    for attribute in piece.data.point {
        let Attribute::DataArray(array) = attribute else {
            continue;
        };
        let comps = array.elem.num_comp() as usize;
        let is_float = matches!(array.data, IOBuffer::F32(_) | IOBuffer::F64(_));
        if comps == 0 || array.data.len() != n * comps {
            return Err(invalid(
                path,
                format!(
                    "array '{}' has {} values, expected {} ({} points x {} components)",
                    array.name,
                    array.data.len(),
                    n * comps,
                    n,
                    comps
                ),
            ));
        }
        match (is_float, comps) {
            (true, 1) => {
                let v = as_f64(path, &array)?;
                out.scalars.insert(array.name, v);
            }
            (true, 3) => {
                let v = as_f64(path, &array)?;
                out.vectors.insert(array.name, triples(&v));
            }
            (false, 1) => {
                let v = array.data.cast_into::<i32>().ok_or_else(|| {
                    invalid(
                        path,
                        format!("integer array '{}' does not fit in i32", array.name),
                    )
                })?;
                out.ints.insert(array.name, v);
            }
            _ => {}
        }
    }
    Ok(out)
}

/// The values of a floating-point array as `f64`.
fn as_f64(path: &Path, array: &DataArray) -> Result<Vec<f64>, IoError> {
    array.data.cast_into::<f64>().ok_or_else(|| {
        invalid(
            path,
            format!("array '{}' cannot be read as floating point", array.name),
        )
    })
}

/// Group a flat coordinate list into 3-vectors (length must be a multiple of 3).
fn triples(flat: &[f64]) -> Vec<[f64; 3]> {
    flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
}

#[cfg(test)]
#[path = "vtu_tests.rs"]
mod tests;
