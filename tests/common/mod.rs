//! Helpers shared by the scenario-error tests: a small valid scenario and line lookups.
// Each test crate that includes this module uses only some of the helpers.
#![allow(dead_code)]

use nureru::scenario::{Scenario, ScenarioError};

/// A small valid scenario: a 6×6×6 water box resting one spacing above a 10×10 plate.
/// Line numbers matter: see `line_of`.
pub const BASE: &str = r#"name = "errors"

[numerics]
l0 = 1.0e-4
dt = 1.0e-5
steps = 1

[fluid]
material = "water"

[[geometry]]
type = "box"
min = [0.0, 0.0, 0.0]
max = [5.0e-4, 5.0e-4, 5.0e-4]

[[geometry]]
type = "plate"
center = [2.0e-4, 2.0e-4, -1.0e-4]
count = [10, 10]
"#;

/// 1-based line of the first line of `text` that starts with `prefix` (after trimming),
/// at or after line `from`.
pub fn line_of(text: &str, prefix: &str, from: usize) -> usize {
    text.lines()
        .enumerate()
        .skip(from.saturating_sub(1))
        .find(|(_, l)| l.trim_start().starts_with(prefix))
        .map(|(i, _)| i + 1)
        .unwrap_or_else(|| panic!("no line starting with {prefix:?} in\n{text}"))
}

/// Line ranges `[header, next header)` of every `[[geometry]]` block.
pub fn geometry_blocks(text: &str) -> Vec<std::ops::Range<usize>> {
    let n = text.lines().count();
    let headers: Vec<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.trim_start().starts_with('['))
        .map(|(i, _)| i + 1)
        .collect();
    headers
        .iter()
        .enumerate()
        .filter(|&(_, &h)| text.lines().nth(h - 1).unwrap().trim() == "[[geometry]]")
        .map(|(k, &h)| h..headers.get(k + 1).copied().unwrap_or(n + 1))
        .collect()
}

pub fn parse_err(text: &str) -> ScenarioError {
    match Scenario::from_toml(text, "errors.toml") {
        Ok(_) => panic!("expected an error for\n{text}"),
        Err(e) => e,
    }
}

/// The error's message names `key`, `.key()` is `key`, `.line()` is `line`, and the
/// message starts with `origin:line:`.
pub fn assert_names(e: &ScenarioError, key: &str, line: usize) {
    let msg = e.to_string();
    assert!(msg.contains(key), "message does not name `{key}`: {msg}");
    assert_eq!(e.key(), Some(key), "{msg}");
    assert_eq!(e.line(), Some(line), "{msg}");
    assert!(
        msg.starts_with(&format!("errors.toml:{line}:")),
        "message does not start with the line: {msg}"
    );
}

/// A fresh scratch directory for a test (removed first if a previous run left it).
pub fn scratch(tag: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("nureru-it-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Run the `nureru` binary with `args` in `cwd`; returns its output and wall time.
pub fn nureru(cwd: &std::path::Path, args: &[&str]) -> (std::process::Output, f64) {
    let t = std::time::Instant::now();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("run nureru");
    (out, t.elapsed().as_secs_f64())
}

/// Assert a refusal: exit code 2, in under `secs` seconds, and stderr containing every
/// one of `needles`. Returns stderr.
pub fn assert_refused(
    (out, secs): (std::process::Output, f64),
    needles: &[&str],
    limit_s: f64,
) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "stderr: {err}");
    for n in needles {
        assert!(err.contains(n), "stderr does not name {n:?}: {err}");
    }
    assert!(secs < limit_s, "took {secs:.2} s: {err}");
    err
}
