//! Nonsense values are refused where they enter, the command-line flags like the file keys
//! (issue 28, defect 5): exit 2 and a message naming the flag or key and the limit.

mod common;

use common::{BASE, assert_refused, nureru, parse_err, scratch};

#[test]
fn end_time_flag_must_be_finite_and_positive() {
    let dir = scratch("checked-endtime");
    let sc = dir.join("s.toml");
    std::fs::write(&sc, BASE).unwrap();
    let out = dir.join("out");
    for v in ["nan", "0", "-1", "inf"] {
        let flag = format!("--end-time={v}");
        let args = [
            "run",
            sc.to_str().unwrap(),
            &flag,
            "--out",
            out.to_str().unwrap(),
            "-q",
        ];
        assert_refused(nureru(&dir, &args), &["--end-time", "finite", "> 0"], 1.0);
        assert!(!out.exists(), "{flag} made an output directory");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// BASE with a `[materials.NAME]` table appended.
fn with_material(body: &str) -> String {
    format!("{BASE}\n[materials.odd]\n{body}\n")
}

#[test]
fn surface_energy_components_must_be_finite_and_non_negative() {
    for c in [
        "[nan, 0.01, 0.01]",
        "[0.02, inf, 0.0]",
        "[-0.01, 0.02, 0.0]",
        "[1e300, 0.0, 0.0]",
    ] {
        let e = parse_err(&with_material(&format!("surface_energy = {c}")));
        assert_eq!(e.key(), Some("materials.odd.surface_energy"), "{c}: {e}");
        assert!(e.to_string().contains("≥ 0"), "{c}: {e}");
    }
}

#[test]
fn density_viscosity_and_surface_tension_have_physical_ranges() {
    for (body, key, limit) in [
        ("density = 1e300", "materials.odd.density", "1e5"),
        ("density = 1e-9", "materials.odd.density", "1e-2"),
        ("viscosity = 1e300", "materials.odd.viscosity", "1e9"),
        ("viscosity = -1.0", "materials.odd.viscosity", "1e9"),
        (
            "surface_tension = 1e300",
            "materials.odd.surface_tension",
            "1e1",
        ),
    ] {
        let e = parse_err(&with_material(body));
        assert_eq!(e.key(), Some(key), "{body}: {e}");
        assert!(
            e.to_string().contains(limit),
            "{body}: no limit {limit} in {e}"
        );
    }
}

#[test]
fn dt_l0_and_sizes_have_physical_ranges() {
    for (from, to, key, limit) in [
        ("dt = 1.0e-5", "dt = 1e-300", "numerics.dt", "1e-12"),
        ("dt = 1.0e-5", "dt = 1e300", "numerics.dt", "1e1"),
        ("l0 = 1.0e-4", "l0 = 1e300", "numerics.l0", "1e1"),
        (
            "max = [5.0e-4, 5.0e-4, 5.0e-4]",
            "max = [5.0e-4, 5.0e-4, 1e300]",
            "geometry[0].max",
            "1e3",
        ),
    ] {
        let e = parse_err(&BASE.replace(from, to));
        assert_eq!(e.key(), Some(key), "{to}: {e}");
        let msg = e.to_string();
        assert!(msg.contains(limit), "{to}: no limit {limit} in {msg}");
        // A huge value is printed in scientific notation, never as 300 digits.
        assert!(msg.len() < 400, "{to}: {msg}");
    }
}

#[test]
fn a_set_value_carrying_more_toml_is_refused() {
    let err = nureru::scenario::Scenario::from_toml_with_overrides(
        BASE,
        "errors.toml",
        &["numerics.dt=2e-5\nl0 = 3".to_string()],
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("--set") && err.contains("one TOML value"),
        "{err}"
    );
}

#[test]
fn a_directory_or_device_as_the_scenario_says_what_it_is() {
    let dir = scratch("checked-notafile");
    let d = dir.to_str().unwrap();
    for (arg, what) in [
        (d, "a directory"),
        ("/dev/null", "not a regular file"),
        ("-", "standard input"),
    ] {
        let (o, _) = nureru(&dir, &["run", arg, "-q"]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{arg}: {err}");
        assert!(
            err.contains(what) && !err.contains("no built-in"),
            "{arg}: {err}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sweep_end_time_is_checked_as_a_flag() {
    let dir = scratch("checked-sweep");
    for v in ["nan", "0", "-1"] {
        let flag = format!("--end-time={v}");
        let out = dir.join("out");
        let args = ["sweep", "--coarse", &flag, "--out", out.to_str().unwrap()];
        let err = assert_refused(nureru(&dir, &args), &["--end-time", "> 0"], 5.0);
        // The flag is named, not a scenario file the user never wrote.
        assert!(!err.contains(".toml:"), "{err}");
        assert!(!out.exists(), "{flag}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Run `nureru args` in `cwd`, killed after 60 s (a hang fails instead of blocking the
/// suite); returns (exit code, stderr).
fn nureru_guarded(cwd: &std::path::Path, args: &[&str]) -> (Option<i32>, String) {
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args(args)
        .current_dir(cwd)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t.elapsed().as_secs() > 60 {
            child.kill().unwrap();
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let o = child.wait_with_output().unwrap();
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// `nureru mesh --smoothing 1e9` hung (issue 28, defect 9a): the compact support (and with
/// it the work) is bounded, each bound named with its flag.
#[test]
fn mesh_sizes_are_bounded_naming_the_flag_and_the_limit() {
    let dir = scratch("checked-mesh");
    let sc = dir.join("s.toml");
    std::fs::write(&sc, BASE).unwrap();
    let run = dir.join("run");
    let (o, _) = nureru(
        &dir,
        &[
            "run",
            sc.to_str().unwrap(),
            "--out",
            run.to_str().unwrap(),
            "-q",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let run = run.to_str().unwrap();
    for (flag, value, needles) in [
        (
            "--smoothing",
            "1e9",
            ["--smoothing", "1000000000", "at most 16"],
        ),
        ("--smoothing", "inf", ["--smoothing", "inf", "at most 16"]),
        (
            "--radius",
            "1e3",
            ["--radius", "1000", "at most 2 l0 = 2e-4 m"],
        ),
        (
            "--smooth-iterations",
            "100000000",
            ["--smooth-iterations", "100000000", "at most 1000"],
        ),
    ] {
        let (code, err) = nureru_guarded(&dir, &["mesh", run, flag, value]);
        assert_eq!(code, Some(2), "{flag} {value}: {err}");
        for n in needles {
            assert!(err.contains(n), "{flag} {value}: no {n:?} in {err}");
        }
    }
    // Inside the bounds it meshes.
    let (code, err) = nureru_guarded(&dir, &["mesh", run, "--smoothing", "6"]);
    assert_eq!(code, Some(0), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
