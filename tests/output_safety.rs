//! `run --force` removes only nureru's own files, and `--out` refuses directories that are
//! never a run's (issue 28, defect 1).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nureru-outsafe-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn nureru(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("run nureru")
}

fn scenario_file(dir: &Path) -> PathBuf {
    let path = dir.join("small.toml");
    std::fs::write(&path, common::BASE).unwrap();
    path
}

#[test]
fn force_keeps_the_users_files_in_output_subdirectories() {
    let root = temp_dir("force");
    let sc = scenario_file(&root);
    let out = root.join("out");
    let (sc_s, out_s) = (sc.to_str().unwrap(), out.to_str().unwrap());
    let first = nureru(&["run", sc_s, "--out", out_s, "-q"], &root);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    assert!(out.join("frames/fluid_000000.vtu").is_file());

    let user = [
        "frames/my_notes.txt",
        "plots/my_figure.png",
        "render/paper_fig.png",
        "notes.md",
    ];
    for f in user {
        let p = out.join(f);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, f.as_bytes()).unwrap();
    }
    // A frame of the earlier run that the new one will not rewrite: it must go.
    std::fs::write(out.join("frames/fluid_000099.vtu"), b"old").unwrap();

    let again = nureru(&["run", sc_s, "--out", out_s, "--force", "-q"], &root);
    assert!(
        again.status.success(),
        "{}",
        String::from_utf8_lossy(&again.stderr)
    );
    for f in user {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            f.as_bytes(),
            "{f} was touched"
        );
    }
    assert!(!out.join("frames/fluid_000099.vtu").exists());
    assert!(out.join("frames/fluid_000000.vtu").is_file());
    assert!(out.join("summary.json").is_file());
    std::fs::remove_dir_all(&root).unwrap();
}

#[test]
fn out_root_home_or_current_directory_is_refused() {
    let root = temp_dir("refuse");
    let sc = scenario_file(&root);
    let sc_s = sc.to_str().unwrap();
    let cwd = root.join("work");
    std::fs::create_dir_all(&cwd).unwrap();
    // "/" last: on a build without the check the harmless cases fail first.
    for out in [".", "..", "/"] {
        let o = nureru(&["run", sc_s, "--out", out, "--force", "-q"], &cwd);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "--out {out}: {err}");
        assert!(err.contains("refusing --out"), "--out {out}: {err}");
    }
    // The home directory, with HOME pointed at a scratch directory of ours.
    let home = root.join("home");
    std::fs::create_dir_all(&home).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args([
            "run",
            sc_s,
            "--out",
            home.to_str().unwrap(),
            "--force",
            "-q",
        ])
        .current_dir(&cwd)
        .env("HOME", &home)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("home directory"), "{err}");
    // Nothing was written anywhere.
    assert_eq!(std::fs::read_dir(&cwd).unwrap().count(), 0);
    assert_eq!(std::fs::read_dir(&home).unwrap().count(), 0);
    assert!(!Path::new("/summary.json").exists());
    std::fs::remove_dir_all(&root).unwrap();
}
