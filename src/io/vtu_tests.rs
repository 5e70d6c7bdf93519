//! Unit tests of [`super`] (the VTU writer and reader), kept apart to keep `vtu.rs` short.
use super::*;
use crate::io::test_support::unique_temp_dir;

/// Positions, pressure, velocity and kind of a synthetic particle set.
type Sample = (Vec<[f64; 3]>, Vec<f64>, Vec<[f64; 3]>, Vec<i32>);

/// Deterministic, non-trivial values (no RNG crate needed).
fn sample(n: usize) -> Sample {
    let points = (0..n)
        .map(|i| {
            let t = i as f64;
            [
                t.sin() * 1e-3,
                (t * 0.37).cos() * 2.5e-3,
                t * 1.234_567_890_123e-5,
            ]
        })
        .collect();
    let pressure = (0..n)
        .map(|i| 101_325.0 + (i as f64 * 0.731).sin() * 1e3 + 1.0 / (i as f64 + 3.0))
        .collect();
    let velocity = (0..n)
        .map(|i| {
            let t = i as f64;
            [
                (t * 0.1).sin() * 0.01,
                -(t * 0.2).cos() * 1e-7,
                t.sqrt() * 1e-300,
            ]
        })
        .collect();
    let kind = (0..n).map(|i| (i % 3) as i32 - 1).collect();
    (points, pressure, velocity, kind)
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn bits3(v: &[[f64; 3]]) -> Vec<u64> {
    v.iter().flatten().map(|x| x.to_bits()).collect()
}

/// The pressure, velocity and kind fields of a frame, as the run writes them.
fn three_fields<'a>(
    pressure: &'a [f64],
    velocity: &'a [[f64; 3]],
    kind: &'a [i32],
) -> [Field<'a>; 3] {
    [
        Field {
            name: "pressure",
            data: FieldData::Scalar(pressure),
        },
        Field {
            name: "velocity",
            data: FieldData::Vector(velocity),
        },
        Field {
            name: "kind",
            data: FieldData::Int(kind),
        },
    ]
}

fn roundtrip(n: usize) {
    let dir = unique_temp_dir("vtu");
    let path = dir.join("frame_000001.vtu");
    let (points, pressure, velocity, kind) = sample(n);
    let fields = three_fields(&pressure, &velocity, &kind);
    write_vtu_with_level(&path, &points, &fields, 1).unwrap();

    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("type=\"UnstructuredGrid\""));
    assert!(text.contains("vtkZLibDataCompressor"));
    assert!(text.contains("type=\"Float64\""));
    assert!(text.contains("type=\"Int32\""));

    let back = read_vtu(&path).unwrap();
    assert_eq!(back.points.len(), n);
    assert_eq!(bits3(&back.points), bits3(&points));
    assert_eq!(bits(&back.scalars["pressure"]), bits(&pressure));
    assert_eq!(bits3(&back.vectors["velocity"]), bits3(&velocity));
    assert_eq!(back.ints["kind"], kind);
    assert_eq!(back.scalars.len(), 1);
    assert_eq!(back.vectors.len(), 1);
    assert_eq!(back.ints.len(), 1);

    // Only the final file remains: no temporary siblings.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn roundtrip_1000_points_bit_identical() {
    roundtrip(1000);
}

#[test]
fn roundtrip_block_aligned_sizes() {
    // 4096 points: every array is an exact multiple of the 32 KiB
    // compression block, an edge case of the block header.
    roundtrip(4096);
    // More than one compression block with a partial last block.
    roundtrip(5000);
}

#[test]
fn uncompressed_level_zero_roundtrip() {
    let dir = unique_temp_dir("vtu-plain");
    let path = dir.join("plain.vtu");
    let (points, pressure, velocity, kind) = sample(300);
    let fields = three_fields(&pressure, &velocity, &kind);
    write_vtu_with_level(&path, &points, &fields, 0).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(!text.contains("compressor="));
    let back = read_vtu(&path).unwrap();
    assert_eq!(bits3(&back.points), bits3(&points));
    assert_eq!(bits(&back.scalars["pressure"]), bits(&pressure));
    assert_eq!(bits3(&back.vectors["velocity"]), bits3(&velocity));
    assert_eq!(back.ints["kind"], kind);

    write_vtu_with_level(&path, &[], &[], 0).unwrap();
    assert_eq!(read_vtu(&path).unwrap(), VtuData::default());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn special_float_values_survive() {
    let dir = unique_temp_dir("vtu-special");
    let path = dir.join("special.vtu");
    let points = vec![[0.0, -0.0, f64::MIN_POSITIVE]; 4];
    let s = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 5e-324];
    write_vtu(
        &path,
        &points,
        &[Field {
            name: "s",
            data: FieldData::Scalar(&s),
        }],
    )
    .unwrap();
    let back = read_vtu(&path).unwrap();
    assert_eq!(bits(&back.scalars["s"]), bits(&s));
    assert_eq!(bits3(&back.points), bits3(&points));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn empty_point_set() {
    let dir = unique_temp_dir("vtu-empty");
    let path = dir.join("empty.vtu");
    let fields = three_fields(&[], &[], &[]);
    write_vtu(&path, &[], &fields).unwrap();
    // VTK rejects a Piece without these attributes, even when empty.
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(
        text.contains("<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\">"),
        "{text}"
    );
    let back = read_vtu(&path).unwrap();
    assert!(back.points.is_empty());
    assert!(back.scalars["pressure"].is_empty());
    assert!(back.vectors["velocity"].is_empty());
    assert!(back.ints["kind"].is_empty());

    write_vtu(&path, &[], &[]).unwrap();
    assert_eq!(read_vtu(&path).unwrap(), VtuData::default());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn wrong_field_length_is_an_error_and_writes_nothing() {
    let dir = unique_temp_dir("vtu-len");
    let path = dir.join("bad.vtu");
    let points = [[0.0; 3]; 3];
    let err = write_vtu(
        &path,
        &points,
        &[Field {
            name: "pressure",
            data: FieldData::Scalar(&[1.0, 2.0]),
        }],
    )
    .unwrap_err();
    assert!(matches!(
        err,
        IoError::FieldLength {
            expected: 3,
            actual: 2,
            ..
        }
    ));
    let msg = err.to_string();
    assert!(msg.contains("pressure") && msg.contains("bad.vtu"), "{msg}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn duplicate_or_empty_field_names_are_errors() {
    let dir = unique_temp_dir("vtu-names");
    let path = dir.join("names.vtu");
    let v = [1.0];
    let dup = [
        Field {
            name: "p",
            data: FieldData::Scalar(&v),
        },
        Field {
            name: "p",
            data: FieldData::Int(&[1]),
        },
    ];
    let err = write_vtu(&path, &[[0.0; 3]], &dup).unwrap_err();
    assert!(matches!(err, IoError::FieldName { .. }));
    let empty = [Field {
        name: "",
        data: FieldData::Scalar(&v),
    }];
    assert!(write_vtu(&path, &[[0.0; 3]], &empty).is_err());
    assert!(!path.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn overwrite_replaces_previous_frame() {
    let dir = unique_temp_dir("vtu-over");
    let path = dir.join("f.vtu");
    write_vtu(&path, &[[1.0, 2.0, 3.0]], &[]).unwrap();
    write_vtu(&path, &[[4.0, 5.0, 6.0], [7.0, 8.0, 9.0]], &[]).unwrap();
    let back = read_vtu(&path).unwrap();
    assert_eq!(back.points, vec![[4.0, 5.0, 6.0], [7.0, 8.0, 9.0]]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn missing_file_error_names_path() {
    let dir = unique_temp_dir("vtu-missing");
    let path = dir.join("nope.vtu");
    let msg = read_vtu(&path).unwrap_err().to_string();
    assert!(msg.contains("nope.vtu"), "{msg}");
    std::fs::remove_dir_all(&dir).unwrap();
}
