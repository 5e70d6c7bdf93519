//! Huge sizes are refused before anything is allocated or built (issue 28, defect 2): each
//! case exits 2 within a second with a message naming the key or flag and the estimate. The
//! stability limits are computed from the scenario alone (defect 2b), so an unstable dt is
//! refused before a big geometry is built.

mod common;

use common::{BASE, assert_refused, nureru, scratch};
use std::path::Path;

/// Write `text` as a scenario file in `dir` and return its path as a string.
fn scenario(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

fn refused(dir: &Path, args: &[&str], needles: &[&str]) -> String {
    let out = dir.join("out");
    let mut all = vec!["run"];
    all.extend_from_slice(args);
    all.extend(["--out", out.to_str().unwrap(), "-q"]);
    let err = assert_refused(nureru(dir, &all), needles, 1.0);
    assert!(!out.exists(), "an output directory was made for {args:?}");
    err
}

#[test]
fn huge_step_counts_on_the_command_line_are_refused() {
    let dir = scratch("budget-steps");
    let sc = scenario(&dir, "s.toml", BASE);
    refused(
        &dir,
        &[&sc, "--steps", "100000000000"],
        &["--steps", "1.000e11", "limit"],
    );
    refused(
        &dir,
        &[&sc, "--steps", "18446744073709551615"],
        &["--steps", "1.845e19"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn huge_end_times_and_tiny_dt_in_the_file_are_refused() {
    let dir = scratch("budget-time");
    let long = BASE.replace("steps = 1\n", "end_time = 1e300\n");
    let sc = scenario(&dir, "long.toml", &long);
    refused(&dir, &[&sc], &["numerics.end_time", "1.000e305", "steps"]);
    // The --set typo of the issue: 0.1 s at dt = 1.5e-15 s.
    let tenth = BASE.replace("steps = 1\n", "end_time = 0.1\n");
    let sc = scenario(&dir, "tenth.toml", &tenth);
    refused(
        &dir,
        &[&sc, "--set", "numerics.dt=1.5e-15"],
        &["numerics.dt", "1e-12"],
    );
    // A dt inside the range that still makes too many steps.
    refused(
        &dir,
        &[&sc, "--set", "numerics.dt=1.5e-11"],
        &["numerics.dt", "6.667e9"],
    );
    // And the same run with a sane dt but --end-time far too long.
    refused(
        &dir,
        &[&sc, "--end-time", "1e9"],
        &["--end-time", "1.000e14"],
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn tiny_l0_is_refused_from_the_shape_volumes() {
    let dir = scratch("budget-l0");
    for l0 in ["1e-6", "1e-7", "1e-300"] {
        let text = BASE.replace("l0 = 1.0e-4", &format!("l0 = {l0}"));
        let sc = scenario(&dir, "l0.toml", &text);
        refused(&dir, &[&sc], &["numerics.l0"]);
    }
    // 1e-6 passes the range check, so it is the particle budget that refuses it: a box of
    // 0.5 mm at l0 = 1 µm is 501^3 = 1.258e8 particles.
    let text = BASE.replace("l0 = 1.0e-4", "l0 = 1e-6");
    let sc = scenario(&dir, "l0.toml", &text);
    refused(&dir, &[&sc], &["1.258e8 particles", "max-particles"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_huge_plate_is_refused_naming_its_count() {
    let dir = scratch("budget-plate");
    let text = BASE.replace("count = [10, 10]", "count = [1000000, 1000000]");
    let sc = scenario(&dir, "plate.toml", &text);
    refused(&dir, &[&sc], &["geometry[1].count", "4.000e12"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn max_particles_sets_the_particle_limit() {
    let dir = scratch("budget-max");
    let sc = scenario(&dir, "s.toml", BASE);
    // BASE makes 216 fluid and 10·10·(1 + 3) plate particles: 616, estimated exactly.
    refused(
        &dir,
        &[&sc, "--max-particles", "600"],
        &["616 particles", "600"],
    );
    let out = dir.join("ok");
    let (o, _) = nureru(
        &dir,
        &[
            "run",
            &sc,
            "--max-particles",
            "700",
            "--out",
            out.to_str().unwrap(),
            "-q",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_analytic_fluid_height_bounds_the_built_one_within_two_spacings() {
    for (name, _) in nureru::scenario::builtin::SCENARIOS {
        let sc = nureru::scenario::builtin::load(name, &[]).unwrap();
        let l0 = sc.numerics.l0;
        let dir = nureru::particles::Vec3::new(0.0, 0.0, -1.0);
        let analytic = nureru::geometry::fluid_extent_along(&sc, &dir);
        let built = nureru::geometry::build(&sc).unwrap();
        let centres = nureru::measure::extent_along(&built.fluid, &dir);
        assert!(
            centres <= analytic + 1e-9 * l0 && analytic <= centres + 2.0 * l0 + 1e-9 * l0,
            "{name}: analytic {analytic:e} m, built centres {centres:e} m"
        );
    }
}

#[test]
fn an_unstable_dt_is_refused_before_a_huge_geometry_is_built() {
    let dir = scratch("stability-early");
    // A 2000 x 2000 plate of 4 layers: 1.6e7 particles, allowed by --max-particles, that
    // take tens of seconds and about 2 GB to build; dt = 0.5 ms is above the Courant limit.
    let text = BASE.replace("count = [10, 10]", "count = [2000, 2000]");
    let sc = dir.join("big.toml");
    std::fs::write(&sc, text).unwrap();
    let out = dir.join("out");
    let r = nureru(
        &dir,
        &[
            "run",
            sc.to_str().unwrap(),
            "--max-particles",
            "20000000",
            "--set",
            "numerics.dt=5e-4",
            "--out",
            out.to_str().unwrap(),
            "-q",
        ],
    );
    assert_refused(r, &["numerics.dt = 5e-4 s", "Courant limit"], 1.0);
    assert!(!out.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
