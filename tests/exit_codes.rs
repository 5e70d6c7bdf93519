//! Exit codes and honest summaries (issue 28, defects 4 and 7 and the calibrate exit code
//! of 9): 0 completed / interrupted / equilibrium, 1 diverged, 2 bad input, 3 I/O failure;
//! summary.json says how a run ended, also on a full disk and on SIGTERM / SIGHUP; a
//! summary left at `running` by a killed process is reported as `abandoned`.

mod common;

use common::{BASE, nureru, scratch};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn summary(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json");
    serde_json::from_str(&text).expect("summary.json is JSON")
}

/// BASE with `steps` steps and a frame and a series row every step.
fn every_step(steps: u64) -> String {
    BASE.replace("steps = 1\n", &format!("steps = {steps}\n"))
        + "\n[output]\nframe_interval = 1.0e-5\nseries_every = 1\n"
}

#[test]
fn a_full_disk_exits_3_with_the_os_error_and_an_honest_summary() {
    let dir = scratch("exit-full");
    let sc = dir.join("s.toml");
    std::fs::write(&sc, every_step(20)).unwrap();
    let out = dir.join("out");
    // Writes: solid.vtu, summary.json, the first frame and its two run.pvd updates, then a
    // series row, a frame and run.pvd twice per step: the disk fills during step 2.
    let o = Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args([
            "run",
            sc.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "-q",
        ])
        .env("NURERU_TEST_DISK_FULL_AFTER", "10")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(err.contains("No space left"), "{err}");
    let s = summary(&out);
    assert_eq!(s["status"], "failed", "{s}");
    let msg = s["message"].as_str().unwrap_or("");
    assert!(
        msg.contains("No space left") && msg.contains("output failed"),
        "{msg}"
    );
    let steps = s["steps"].as_u64().unwrap();
    assert!((1..20).contains(&steps), "steps {steps}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn calibrate_exits_1_when_its_drop_diverges() {
    let dir = scratch("exit-calibrate");
    let (o, _) = nureru(
        &dir,
        &[
            "calibrate",
            "--radius",
            "3",
            "--steps",
            "5",
            "--average-from",
            "0",
            "--set",
            "numerics.blowup_courant=1e-12",
        ],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("diverged"), "{err}");
    assert_eq!(o.status.code(), Some(1), "{err}");
    // Bad input stays 2.
    let (o, _) = nureru(&dir, &["calibrate", "--radius", "100"]);
    assert_eq!(o.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `nureru run SCENARIO EXTRA… --out OUT -q` in the background, its stderr piped.
fn spawn_run(sc: &Path, out: &Path, extra: &[&str]) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args(["run", sc.to_str().unwrap()])
        .args(extra)
        .args(["--out", out.to_str().unwrap(), "-q"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Start a long run in the background and wait until it is stepping (summary.json written
/// and the first frame there). Returns the child and its output directory.
fn start_long_run(dir: &Path) -> (std::process::Child, std::path::PathBuf) {
    let sc = dir.join("long.toml");
    std::fs::write(&sc, BASE.replace("steps = 1\n", "steps = 10000000\n")).unwrap();
    let out = dir.join("out");
    let child = spawn_run(&sc, &out, &[]);
    let t = Instant::now();
    while !out.join("frames/fluid_000000.vtu").exists() {
        assert!(
            t.elapsed() < Duration::from_secs(20),
            "the run did not start"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(200));
    (child, out)
}

fn signal(child: &std::process::Child, sig: &str) {
    let ok = Command::new("kill")
        .args([sig, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(ok.success());
}

#[test]
fn sigterm_and_sighup_leave_an_interrupted_summary() {
    for sig in ["-TERM", "-HUP"] {
        let dir = scratch(&format!("exit-signal{sig}"));
        let (child, out) = start_long_run(&dir);
        signal(&child, sig);
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(0), "{sig}: {err}");
        let s = summary(&out);
        assert_eq!(s["status"], "interrupted", "{sig}: {s}");
        assert!(s["steps"].as_u64().unwrap() > 0, "{sig}: {s}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn a_killed_run_is_reported_as_abandoned() {
    let dir = scratch("exit-abandoned");
    let (mut child, out) = start_long_run(&dir);
    signal(&child, "-KILL");
    child.wait().unwrap();
    assert_eq!(summary(&out)["status"], "running");
    let v = nureru::report::read_summary(&out).unwrap();
    assert_eq!(v["status"], "abandoned", "{v}");
    let msg = v["message"].as_str().unwrap();
    assert!(
        msg.contains("gone") && msg.contains("1 fluid frame"),
        "{msg}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// SIGTERM during the set-up (defect 3): the build of a 1.6e7-particle plate (allowed by
/// --max-particles; tens of seconds and GBs to build) stops within 2 s with exit 0, saying
/// it was interrupted; nothing claims a run that did not happen.
#[test]
fn sigterm_during_the_set_up_stops_it_within_two_seconds() {
    let dir = scratch("exit-setup");
    let sc = dir.join("big.toml");
    std::fs::write(
        &sc,
        BASE.replace("count = [10, 10]", "count = [2000, 2000]"),
    )
    .unwrap();
    let out = dir.join("out");
    let mut child = spawn_run(&sc, &out, &["--max-particles", "20000000"]);
    std::thread::sleep(Duration::from_millis(1000));
    assert!(
        child.try_wait().unwrap().is_none(),
        "the set-up ended early"
    );
    signal(&child, "-TERM");
    let t = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if t.elapsed() > Duration::from_secs(10) {
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let secs = t.elapsed().as_secs_f64();
    if status.is_none() {
        child.kill().unwrap();
    }
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(secs < 2.0, "still running {secs:.1} s after SIGTERM: {err}");
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    if out.join("summary.json").exists() {
        let s = summary(&out);
        assert_eq!(s["status"], "interrupted", "{s}");
        assert_eq!(s["steps"], 0, "{s}");
    } else {
        assert!(err.contains("nothing was written"), "{err}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
