//! Surface meshes from particle frames (splashsurf_lib): a lattice sphere of radius 10 l0 must
//! give a closed surface enclosing the particles' volume N l0³, and the mesh utilities must
//! reproduce exact values on simple shapes.

use nureru::geometry;
use nureru::mesh::{FrameSel, Mesh, MeshParams, mesh_run, reconstruct};
use nureru::scenario::Scenario;

const L0: f64 = 1.0e-4;

/// Fluid particles of a lattice sphere of radius `r_l0 · l0` built by the geometry module.
fn lattice_sphere(r_l0: f64) -> Vec<[f64; 3]> {
    let text = format!(
        "name = \"sphere\"\n[numerics]\nl0 = {L0:e}\ndt = 1.0e-5\nsteps = 1\n[fluid]\nmaterial = \"water\"\n\
         [[geometry]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = {:e}\n",
        r_l0 * L0
    );
    let sc = Scenario::from_toml(&text, "sphere.toml").unwrap_or_else(|e| panic!("{e}"));
    let built = geometry::build(&sc).unwrap_or_else(|(k, m)| panic!("{k}: {m}"));
    built.fluid.iter().map(|p| [p.x, p.y, p.z]).collect()
}

#[test]
fn lattice_sphere_mesh_is_closed_and_holds_the_particle_volume() {
    let pts = lattice_sphere(10.0);
    let n = pts.len();
    let mesh = reconstruct(&pts, L0, &MeshParams::default(), "sphere").expect("mesh");
    let e = mesh.edge_stats();
    let v = mesh.signed_volume();
    let want = n as f64 * L0.powi(3);
    let r_eq = (3.0 * v.abs() / (4.0 * std::f64::consts::PI)).cbrt();
    println!(
        "{n} particles: {} vertices, {} triangles, {} edges ({} boundary, {} non-manifold); \
         volume {v:.4e} m3 vs N l0^3 {want:.4e} ({:+.2} %), r_eq = {:.3} l0",
        mesh.vertices.len(),
        mesh.triangles.len(),
        e.edges,
        e.boundary,
        e.non_manifold,
        100.0 * (v / want - 1.0),
        r_eq / L0
    );
    assert!(e.is_closed(), "not closed: {e:?}");
    // Closed triangle mesh: every edge in exactly two triangles, so 3 T = 2 E.
    assert_eq!(3 * mesh.triangles.len(), 2 * e.edges);
    // Outward orientation (positive volume) and 5 % of N l0^3.
    assert!(v > 0.0, "inward-facing triangles: volume {v}");
    assert!((v / want - 1.0).abs() < 0.05, "volume {v} vs {want}");
    // Every vertex lies on a sphere of the equivalent radius to within one spacing.
    let c = mesh.centroid();
    for p in &mesh.vertices {
        let d = ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2)).sqrt();
        assert!(
            (d - r_eq).abs() < L0,
            "vertex at {d} from the centre, r_eq {r_eq}"
        );
    }
}

#[test]
fn smoothing_keeps_the_sphere_closed_and_its_volume() {
    let pts = lattice_sphere(6.0);
    let raw = reconstruct(&pts, L0, &MeshParams::default(), "sphere").expect("mesh");
    let params = MeshParams {
        smooth_iterations: Some(5),
        ..MeshParams::default()
    };
    let smooth = reconstruct(&pts, L0, &params, "sphere").expect("mesh");
    assert!(smooth.edge_stats().is_closed());
    let (v0, v1) = (raw.signed_volume(), smooth.signed_volume());
    println!(
        "volume raw {v0:.4e}, smoothed {v1:.4e} ({:+.2} %)",
        100.0 * (v1 / v0 - 1.0)
    );
    // Laplacian smoothing shrinks a convex body, but only slightly for 5 iterations.
    assert!(v1 < v0 && v1 > 0.97 * v0, "{v0} -> {v1}");
}

/// Unit cube with outward triangles.
fn cube() -> Mesh {
    let vertices = (0..8)
        .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
        .collect();
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    Mesh {
        vertices,
        triangles,
    }
}

#[test]
fn cube_utilities_are_exact_and_a_hole_is_found() {
    let mut m = cube();
    assert!((m.signed_volume() - 1.0).abs() < 1e-12);
    assert!((m.area() - 6.0).abs() < 1e-12);
    assert!(m.edge_stats().is_closed());
    assert_eq!(m.edge_stats().edges, 18);
    m.triangles.pop();
    let e = m.edge_stats();
    assert!(!e.is_closed());
    assert_eq!(e.boundary, 3);
}

#[test]
fn bad_parameters_and_run_dirs_are_clear_errors() {
    let pts = lattice_sphere(3.0);
    let bad = MeshParams {
        iso: Some(1.5),
        ..MeshParams::default()
    };
    let err = reconstruct(&pts, L0, &bad, "sphere")
        .unwrap_err()
        .to_string();
    assert!(err.contains("iso"), "{err}");
    let err = reconstruct(&[], L0, &MeshParams::default(), "empty")
        .unwrap_err()
        .to_string();
    assert!(err.contains("no particles"), "{err}");
    let nowhere = std::path::Path::new("/nonexistent/nureru-run");
    let err = mesh_run(nowhere, FrameSel::Last, &MeshParams::default())
        .unwrap_err()
        .to_string();
    assert!(err.contains("/nonexistent/nureru-run"), "{err}");
    let table = "radius = 5e-5\nsmoothing = 6.0\niso = 0.6\ncube = 0.5\nsmooth_iterations = 2\n";
    let parsed: MeshParams = toml::from_str(table).expect("a full [output.mesh] table parses");
    let r = parsed.resolve(L0).expect("valid");
    assert!((r.compact_support - 3.0e-4).abs() < 1e-12 && (r.cube_size - 2.5e-5).abs() < 1e-12);
    assert_eq!((r.iso, r.smooth_iterations), (0.6, 2));
    let unknown: Result<MeshParams, _> = toml::from_str("radius = 1e-4\nsmothing = 3.0\n");
    assert!(unknown.is_err(), "unknown keys must be rejected");
}

#[test]
fn boundary_iso_matches_a_hand_sum_and_the_bulk() {
    // For compact support 2 l0 the half-space face value, by an independent summation in
    // the module's derivation, is 0.586; it must lie between 1/2 (plain smoothed indicator)
    // and 1 (bulk), and grow with the support (the outer layer's deficit grows).
    let iso2 = nureru::mesh::boundary_iso(2.0);
    let iso3 = nureru::mesh::boundary_iso(3.0);
    println!("boundary iso: {iso2:.4} (support 2 l0), {iso3:.4} (3 l0)");
    assert!((iso2 - 0.586).abs() < 0.002, "{iso2}");
    assert!(iso3 > iso2 && iso3 < 1.0);
}

#[test]
fn a_far_splash_particle_gives_a_second_closed_blob() {
    // A lone particle 60 spacings away (a splash) must neither fail nor open the mesh. The
    // field of a lone particle is W(r)/W(0) (its own density is m W(0)), which for support
    // 2 l0 falls to the iso 0.586 at r = 0.635 l0: a ball of 1.07 l0^3.
    let mut pts = lattice_sphere(4.0);
    let main = reconstruct(&pts, L0, &MeshParams::default(), "sphere").expect("mesh");
    pts.push([60.0 * L0, 0.0, 0.0]);
    let both = reconstruct(&pts, L0, &MeshParams::default(), "splash").expect("mesh");
    assert!(both.edge_stats().is_closed());
    let blob = both.signed_volume() - main.signed_volume();
    println!("splash blob volume {:.3} l0^3", blob / L0.powi(3));
    let ball = 4.0 / 3.0 * std::f64::consts::PI * (0.635 * L0).powi(3);
    assert!(
        (blob / ball - 1.0).abs() < 0.15,
        "blob volume {blob} vs {ball}"
    );
}

/// `[output.mesh]` meshes every frame during the run: a free water ball without gravity or
/// surface tension barely moves in 20 steps, so each of its meshes must be closed and hold
/// N l0³ to 5 %, like the static sphere above. A bad table is refused naming its key.
#[test]
fn output_mesh_writes_a_closed_mesh_per_frame_during_the_run() {
    let base = format!(
        "name = \"ball\"\n[numerics]\nl0 = {L0:e}\ndt = 1.0e-5\nsteps = 20\ngravity = [0.0, 0.0, 0.0]\n\
         [fluid]\nmaterial = \"water\"\n[[geometry]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\n\
         radius = 6.0e-4\n[output]\nframe_interval = 1.0e-4\n"
    );
    let err = Scenario::from_toml(&format!("{base}[output.mesh]\ncube = -1.0\n"), "ball.toml")
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("output.mesh") && err.contains("ball.toml"),
        "{err}"
    );
    let sc = Scenario::from_toml(&format!("{base}[output.mesh]\n"), "ball.toml").expect("valid");
    let out = std::env::temp_dir().join(format!("nureru-mesh-run-{}", std::process::id()));
    let opts = nureru::run::RunOptions::quiet_into(out.clone());
    let n = lattice_sphere(6.0).len();
    let run = nureru::run::run(sc, &opts).expect("run");
    assert!(run.ok(), "{:?}", run.summary.message);
    let mut plys: Vec<_> = std::fs::read_dir(out.join("meshes"))
        .expect("meshes/ written")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ply"))
        .collect();
    plys.sort();
    let frames = std::fs::read_dir(out.join("frames")).unwrap().count() - 1; // minus solid.vtu
    assert_eq!(plys.len(), frames, "one mesh per fluid frame");
    assert!(frames >= 3, "{frames} frames");
    for f in 0..frames {
        let stem = out.join("meshes").join(format!("fluid_{f:06}"));
        assert!(stem.with_extension("obj").is_file(), "{}", stem.display());
    }
    // The last frame's mesh is the one `nureru mesh` makes from the frame file, and it is a
    // closed surface holding the particle volume.
    let last = format!("fluid_{:06}", frames - 1);
    let pts = nureru::io::vtu::read_vtu(&out.join("frames").join(format!("{last}.vtu")))
        .expect("last frame")
        .points;
    let mesh = reconstruct(&pts, L0, &MeshParams::default(), "last").expect("mesh");
    // (The frame file rounds positions, so compare the face counts of the PLY headers.)
    let faces = |ply: &[u8]| -> usize {
        let head = String::from_utf8_lossy(&ply[..ply.len().min(400)]).to_string();
        let line = head
            .lines()
            .find(|l| l.starts_with("element face"))
            .expect("header");
        line[13..].trim().parse().expect("face count")
    };
    let during = std::fs::read(out.join("meshes").join(format!("{last}.ply"))).unwrap();
    let (a, b) = (faces(&during), faces(&nureru::mesh::mesh_to_ply(&mesh)));
    assert!(
        a.abs_diff(b) * 100 <= b,
        "run mesh {a} faces, nureru mesh {b}"
    );
    let (v, want) = (mesh.signed_volume(), n as f64 * L0.powi(3));
    assert!(mesh.edge_stats().is_closed());
    assert!((v / want - 1.0).abs() < 0.05, "volume {v} vs {want}");
    let _ = std::fs::remove_dir_all(&out);
}
