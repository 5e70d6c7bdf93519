//! Pictures: the goniometer must read a spherical cap's contact angle back from the rendered
//! side-view image to 3°, pictures must have their size and real content, and a run
//! directory must render to PNGs and a GIF.

use nureru::geometry::{self, cap_radius};
use nureru::io::pvd::PvdWriter;
use nureru::io::vtu::{Field, FieldData, write_vtu};
use nureru::mesh::{FrameSel, Mesh, MeshParams, mesh_run};
use nureru::render::goniometer::{GonioParams, liquid_mask, measure};
use nureru::render::raster::box_mesh;
use nureru::render::{RenderOptions, Scene, View, render, render_gif, render_run};
use nureru::scenario::Scenario;
use std::f64::consts::PI;
use std::path::PathBuf;

/// Closed triangulated spherical cap of contact angle `theta` on the plane z = 0: a sphere of
/// radius `rc` centred at z = −rc cos θ, cut by the plane, with a flat base disc.
fn cap_mesh(theta: f64, rc: f64, rings: usize, segs: usize) -> Mesh {
    let zc = -rc * theta.cos();
    let mut m = Mesh::default();
    m.vertices.push([0.0, 0.0, zc + rc]);
    for i in 1..=rings {
        let phi = theta * i as f64 / rings as f64;
        for j in 0..segs {
            let a = 2.0 * PI * j as f64 / segs as f64;
            let z = if i == rings { 0.0 } else { zc + rc * phi.cos() };
            m.vertices
                .push([rc * phi.sin() * a.cos(), rc * phi.sin() * a.sin(), z]);
        }
    }
    let ring = |i: usize, j: usize| 1 + (i - 1) * segs + j % segs;
    for j in 0..segs {
        m.triangles.push([0, ring(1, j), ring(1, j + 1)]);
    }
    for i in 1..rings {
        for j in 0..segs {
            let (a, b, c, d) = (
                ring(i, j),
                ring(i + 1, j),
                ring(i + 1, j + 1),
                ring(i, j + 1),
            );
            m.triangles.push([a, b, c]);
            m.triangles.push([a, c, d]);
        }
    }
    let centre = m.vertices.len();
    m.vertices.push([0.0, 0.0, 0.0]);
    for j in 0..segs {
        m.triangles
            .push([centre, ring(rings, j + 1), ring(rings, j)]);
    }
    m
}

fn cap_scene(theta_deg: f64) -> Scene {
    let rc = cap_radius(2.0e-9, theta_deg.to_radians());
    let liquid = cap_mesh(theta_deg.to_radians(), rc, 180, 360);
    let (lo, hi) = liquid.bounds().expect("cap");
    let w = hi[0] - lo[0];
    Scene {
        liquid,
        solid: box_mesh([-3.0 * w, -3.0 * w, -0.2 * w], [3.0 * w, 3.0 * w, 0.0]),
        frame: Some((
            [lo[0] - 0.2 * w, lo[1], -0.3 * w],
            [hi[0] + 0.2 * w, hi[1], hi[2]],
        )),
        time: Some(1.5e-3),
        gonio_skip: 0.0,
    }
}

#[test]
fn goniometer_reads_spherical_cap_angles_from_the_picture() {
    for theta in [60.0, 90.0, 120.0] {
        let scene = cap_scene(theta);
        let opt = RenderOptions {
            view: View::Side,
            width: 800,
            height: 600,
            annotate: false,
            angle: None,
        };
        let pic = render(&scene, &opt).expect("render");
        let g = measure(&liquid_mask(&pic.pixmap), &GonioParams::default()).expect("reading");
        println!(
            "cap {theta} deg: measured {:.2} (left {:.2}, right {:.2}; {} + {} points), baseline y {:.1}",
            g.mean_deg,
            g.left.angle_deg,
            g.right.angle_deg,
            g.left.points,
            g.right.points,
            g.baseline_y
        );
        for a in [g.mean_deg, g.left.angle_deg, g.right.angle_deg] {
            assert!((a - theta).abs() < 3.0, "cap {theta}: measured {a}");
        }
        // The picture's own reading (made by `render` for the side view) is the same one.
        let own = pic.gonio.expect("side view reading");
        assert!((own.mean_deg - g.mean_deg).abs() < 1e-9);
    }
}

#[test]
fn local_fit_near_the_contact_line_also_reads_the_cap() {
    // A band of 30 % of the drop height above the baseline: a local reading.
    let scene = cap_scene(120.0);
    let opt = RenderOptions {
        view: View::Side,
        width: 1000,
        height: 800,
        annotate: false,
        angle: None,
    };
    let pic = render(&scene, &opt).expect("render");
    let p = GonioParams {
        skip_px: 2.0,
        band_frac: 0.3,
    };
    let g = measure(&liquid_mask(&pic.pixmap), &p).expect("reading");
    println!("local 120 deg: {:.2}", g.mean_deg);
    assert!((g.mean_deg - 120.0).abs() < 3.0, "{}", g.mean_deg);
}

#[test]
fn goniometer_refuses_a_picture_without_liquid() {
    let mask = nureru::render::goniometer::Mask {
        width: 20,
        height: 10,
        data: vec![false; 200],
    };
    let err = measure(&mask, &GonioParams::default())
        .unwrap_err()
        .to_string();
    assert!(err.contains("no liquid"), "{err}");
}

fn png_stats(path: &std::path::Path) -> (u32, u32, usize) {
    let pm = tiny_skia::Pixmap::load_png(path).expect("PNG decodes");
    let mut colours: Vec<[u8; 4]> = pm
        .pixels()
        .iter()
        .map(|p| [p.red(), p.green(), p.blue(), p.alpha()])
        .collect();
    colours.sort_unstable();
    colours.dedup();
    (pm.width(), pm.height(), colours.len())
}

/// A run directory like `nureru run` writes, with two frames of a lattice cap on a plate.
fn fake_run(tag: &str, splash: Option<[f64; 3]>) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nureru-render-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("frames")).expect("mkdir");
    let text = "name = \"cap\"\n[numerics]\nl0 = 1.0e-4\ndt = 1.0e-5\nsteps = 1\n[fluid]\n\
                material = \"water\"\n[[geometry]]\ntype = \"cap\"\nbase_center = [0.0, 0.0, 0.0]\n\
                contact_angle_deg = 70.0\nvolume = 1.0e-9\n[[geometry]]\ntype = \"plate\"\n\
                center = [0.0, 0.0, -1.0e-4]\ncount = [40, 40]\n";
    let sc = Scenario::from_toml(text, "cap.toml").unwrap_or_else(|e| panic!("{e}"));
    let built = geometry::build(&sc).unwrap_or_else(|(k, m)| panic!("{k}: {m}"));
    std::fs::write(dir.join("scenario.toml"), sc.to_toml()).expect("scenario");
    let mut fluid: Vec<[f64; 3]> = built.fluid.iter().map(|p| [p.x, p.y, p.z]).collect();
    fluid.extend(splash);
    let solid: Vec<[f64; 3]> = built.solid.iter().map(|(p, _)| [p.x, p.y, p.z]).collect();
    let kind: Vec<i32> = built.solid.iter().map(|(_, k)| *k as i32).collect();
    let kf = vec![0; fluid.len()];
    write_vtu(
        &dir.join("frames/solid.vtu"),
        &solid,
        &[Field {
            name: "kind",
            data: FieldData::Int(&kind),
        }],
    )
    .expect("solid");
    let mut pvd = PvdWriter::new(dir.join("run.pvd"));
    for (n, t) in [(0u64, 0.0), (5, 1.0e-3)] {
        let file = format!("frames/fluid_{n:06}.vtu");
        write_vtu(
            &dir.join(&file),
            &fluid,
            &[Field {
                name: "kind",
                data: FieldData::Int(&kf),
            }],
        )
        .expect("frame");
        pvd.push(t, file, 0).expect("pvd");
        pvd.push(t, "frames/solid.vtu", 1).expect("pvd");
    }
    dir
}

#[test]
fn run_directory_renders_pngs_gif_and_meshes() {
    let dir = fake_run("all", None);
    let pngs = render_run(&dir, FrameSel::All, View::Side, (640, 480)).expect("render");
    assert_eq!(pngs.len(), 2);
    assert!(pngs[1].ends_with("render/side_000005.png"), "{:?}", pngs[1]);
    for p in &pngs {
        let (w, h, colours) = png_stats(p);
        println!("{}: {w}x{h}, {colours} colours", p.display());
        assert_eq!((w, h), (640, 480));
        assert!(colours > 200, "picture looks blank: {colours} colours");
    }
    for view in [View::Oblique, View::Top] {
        let p = render_run(&dir, FrameSel::Last, view, (320, 240)).expect("render");
        let (w, h, colours) = png_stats(&p[0]);
        assert_eq!((w, h), (320, 240));
        assert!(colours > 100, "{view:?} looks blank: {colours} colours");
    }
    let gif = render_gif(&dir, FrameSel::All, View::Side, (320, 240)).expect("gif");
    let bytes = std::fs::read(&gif).expect("gif written");
    assert!(bytes.starts_with(b"GIF89a"), "not a GIF");
    let meshes = mesh_run(&dir, FrameSel::One(5), &MeshParams::default()).expect("mesh");
    assert_eq!(meshes.len(), 2);
    assert!(
        std::fs::read(&meshes[0])
            .expect("ply")
            .starts_with(b"ply\n")
    );
    let err = render_run(&dir, FrameSel::One(7), View::Side, (640, 480))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("no frame 7") && err.contains("run.pvd"),
        "{err}"
    );
    let err = render_run(&dir, FrameSel::Last, View::Side, (4, 4))
        .unwrap_err()
        .to_string();
    assert!(err.contains("4x4"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_splashed_particle_does_not_shrink_the_drop_in_the_picture() {
    // One particle 5 mm away from a drop about 1.8 mm wide: the framing ignores it, so the
    // drop still spans more than a third of the picture and the goniometer still reads it.
    let dir = fake_run("splash", Some([5.0e-3, 0.0, 2.0e-4]));
    let png = render_run(&dir, FrameSel::Last, View::Side, (640, 480)).expect("render");
    let pm = tiny_skia::Pixmap::load_png(&png[0]).expect("PNG");
    let mask = liquid_mask(&pm);
    let cols = (0..mask.width)
        .filter(|&x| (0..mask.height).any(|y| mask.data[(y * mask.width + x) as usize]))
        .count();
    println!("drop spans {cols} of {} columns", mask.width);
    assert!(
        cols as f64 > 0.33 * mask.width as f64,
        "drop spans only {cols} columns"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// `nureru render` refuses any summary.json that is not one nureru writes (issue 28, defect
/// 9b: random bytes were accepted while a truncated file was refused), with exit 2 and the
/// file named; a killed run's summary (`running`, its process gone) is still rendered, and
/// read as `abandoned`.
#[test]
fn render_refuses_a_summary_json_that_is_not_a_summary() {
    let dir = fake_run("badsummary", None);
    let render = |dir: &std::path::Path| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_nureru"))
            .args([
                "render",
                dir.to_str().unwrap(),
                "--width",
                "160",
                "--height",
                "120",
            ])
            .output()
            .expect("nureru render");
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    // Bytes of a fixed pseudo-random sequence (not UTF-8).
    let mut x: u32 = 0x9e37_79b9;
    let noise: Vec<u8> = (0..4096)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            (x >> 24) as u8
        })
        .collect();
    let cases: [(&str, Vec<u8>); 5] = [
        ("random bytes", noise),
        (
            "truncated",
            b"{\"scenario\": \"cap\", \"status\": \"compl".to_vec(),
        ),
        ("an array", b"[1, 2, 3]".to_vec()),
        ("an object without status", b"{\"steps\": 3}".to_vec()),
        ("a number status", b"{\"status\": 7}".to_vec()),
    ];
    for (what, bytes) in cases {
        std::fs::write(dir.join("summary.json"), bytes).unwrap();
        let (code, err) = render(&dir);
        assert_eq!(code, Some(2), "{what}: {err}");
        assert!(err.contains("summary.json"), "{what}: {err}");
    }
    // A killed run's summary: status running, and a pid no process has (above pid_max).
    std::fs::write(
        dir.join("summary.json"),
        "{\"scenario\": \"cap\", \"status\": \"running\", \"steps\": 0, \"pid\": 4294967295}",
    )
    .unwrap();
    let (code, err) = render(&dir);
    assert_eq!(code, Some(0), "{err}");
    let v = nureru::report::read_summary(&dir).unwrap();
    assert_eq!(v["status"], "abandoned", "{v}");
    std::fs::remove_dir_all(&dir).unwrap();
}
