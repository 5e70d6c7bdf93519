//! The frames of a run honour `output.zlib_level`: uncompressed by default, zlib when asked,
//! and the same particles either way.

use nureru::io::vtu::read_vtu;
use nureru::run::{RunOptions, run};
use nureru::scenario::Scenario;

/// A small free water ball (no walls, no surface model), two frames.
fn ball(extra: &str) -> Scenario {
    let text = format!(
        "name = \"ball\"\n[numerics]\nl0 = 1.0e-4\ndt = 1.0e-5\nsteps = 4\n\
         gravity = [0.0, 0.0, -9.81]\n[fluid]\nmaterial = \"water\"\n[[geometry]]\n\
         type = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 4.0e-4\n[output]\n{extra}"
    );
    Scenario::from_toml(&text, "ball.toml").expect("valid scenario")
}

fn run_into(sc: Scenario, tag: &str) -> std::path::PathBuf {
    let out = std::env::temp_dir().join(format!("nureru-frames-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let r = run(sc, &RunOptions::quiet_into(out.clone())).expect("run");
    assert!(r.ok(), "{:?}", r.summary.message);
    out
}

#[test]
fn frames_are_uncompressed_by_default_and_zlib_on_request() {
    let plain = run_into(ball(""), "plain");
    let zlib = run_into(ball("zlib_level = 3\n"), "zlib");
    let last = "frames/fluid_000001.vtu";
    let text = |dir: &std::path::Path| std::fs::read_to_string(dir.join(last)).expect("frame");
    assert!(
        !text(&plain).contains("compressor="),
        "default frame is compressed"
    );
    assert!(
        text(&zlib).contains("vtkZLibDataCompressor"),
        "zlib frame is not"
    );
    let solid = |dir: &std::path::Path| std::fs::read_to_string(dir.join("frames/solid.vtu"));
    assert!(!solid(&plain).expect("solid frame").contains("compressor="));
    // The same run (deterministic), so the same particles, bit for bit.
    let (a, b) = (
        read_vtu(&plain.join(last)).expect("read"),
        read_vtu(&zlib.join(last)).expect("read"),
    );
    assert!(a.points.len() > 200, "{} points", a.points.len());
    assert_eq!(a, b);
    std::fs::remove_dir_all(&plain).ok();
    std::fs::remove_dir_all(&zlib).ok();
}
