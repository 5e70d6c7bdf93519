//! Choosing and preparing a run's output directory.
//!
//! The rule is that `nureru` never overwrites anything it was not asked to:
//!
//! * With an explicit `--out DIR`, a missing or empty `DIR` is used as is; a
//!   non-empty one is refused unless `--force` is given, and even then only the
//!   files and directories that `nureru` itself writes ([`NURERU_OUTPUTS`]) are
//!   removed. Anything else in `DIR` is left alone.
//! * Without `--out`, the run goes to `BASE/NAME`, or to the first of
//!   `BASE/NAME-2`, `BASE/NAME-3`, ... that is missing or empty.
//!
//! In both cases a `frames/` subdirectory is created.

use std::fs;
use std::path::{Path, PathBuf};

use super::IoError;

/// Top-level names that `nureru` writes into an output directory. These, and
/// only these, are removed when an existing directory is reused with `--force`.
/// Names ending in `/` are directories (removed with their contents).
pub const NURERU_OUTPUTS: &[&str] = &[
    "summary.json",
    "scenario.toml",
    "series.csv",
    "run.pvd",
    "report.html",
    "frames/",
    "plots/",
    "meshes/",
    "render/",
    "sweep.csv",
    "sweep.md",
    "sweep.png",
];

/// Name of the frame subdirectory created inside every output directory.
pub const FRAMES_DIR: &str = "frames";

/// Highest `-N` suffix tried before giving up on finding a free default directory.
const MAX_SUFFIX: u32 = 100_000;

/// Choose, create and return the output directory of a run.
///
/// * `requested = Some(dir)`: create `dir` if missing; use it if empty; if it
///   is non-empty, return [`IoError::OutputDirNotEmpty`] unless `force`, in
///   which case only [`NURERU_OUTPUTS`] are deleted from it.
/// * `requested = None`: use `default_base/name`, or `name-2`, `name-3`, ...
///   if the earlier ones exist and are not empty (never overwrite).
///
/// The `frames/` subdirectory is created in the returned directory.
pub fn prepare_output_dir(
    requested: Option<&Path>,
    default_base: &Path,
    name: &str,
    force: bool,
) -> Result<PathBuf, IoError> {
    let dir = match requested {
        Some(dir) => prepare_requested(dir, force)?,
        None => claim_default(default_base, name)?,
    };
    let frames = dir.join(FRAMES_DIR);
    fs::create_dir_all(&frames).map_err(|e| IoError::io("create directory", &frames, e))?;
    Ok(dir)
}

/// Handle an explicit `--out` directory.
fn prepare_requested(dir: &Path, force: bool) -> Result<PathBuf, IoError> {
    match fs::metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            fs::create_dir_all(dir).map_err(|e| IoError::io("create directory", dir, e))?;
            return Ok(dir.to_path_buf());
        }
        Err(e) => return Err(IoError::io("inspect", dir, e)),
        Ok(meta) if !meta.is_dir() => {
            return Err(IoError::NotADirectory {
                path: dir.to_path_buf(),
            });
        }
        Ok(_) => {}
    }
    if is_empty_dir(dir)? {
        return Ok(dir.to_path_buf());
    }
    if !force {
        return Err(IoError::OutputDirNotEmpty {
            path: dir.to_path_buf(),
        });
    }
    remove_previous_outputs(dir)?;
    Ok(dir.to_path_buf())
}

/// Delete `nureru`'s own outputs from `dir`, and nothing else.
fn remove_previous_outputs(dir: &Path) -> Result<(), IoError> {
    for entry in NURERU_OUTPUTS {
        let (name, want_dir) = match entry.strip_suffix('/') {
            Some(name) => (name, true),
            None => (*entry, false),
        };
        let path = dir.join(name);
        // symlink_metadata: a symlink is removed itself, never followed.
        let meta = match fs::symlink_metadata(&path) {
            Ok(meta) => meta,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
            Err(e) => return Err(IoError::io("inspect", &path, e)),
        };
        let ty = meta.file_type();
        if ty.is_dir() {
            if want_dir {
                fs::remove_dir_all(&path).map_err(|e| IoError::io("remove directory", &path, e))?;
            }
            // A directory where nureru writes a file is not nureru's: keep it.
        } else if ty.is_file() || ty.is_symlink() {
            fs::remove_file(&path).map_err(|e| IoError::io("remove", &path, e))?;
        }
    }
    Ok(())
}

/// Pick the first free `base/name`, `base/name-2`, ... and create it.
fn claim_default(base: &Path, name: &str) -> Result<PathBuf, IoError> {
    if name.is_empty()
        || name == "."
        || name == ".."
        || name.contains(['/', '\\'])
        || name.contains('\0')
    {
        return Err(IoError::InvalidRunName {
            base: base.to_path_buf(),
            name: name.to_string(),
        });
    }
    fs::create_dir_all(base).map_err(|e| IoError::io("create directory", base, e))?;
    for k in 1..=MAX_SUFFIX {
        let candidate = if k == 1 {
            base.join(name)
        } else {
            base.join(format!("{name}-{k}"))
        };
        // create_dir (not _all) claims the name atomically against a
        // concurrent run; an existing empty directory may be reused.
        match fs::create_dir(&candidate) {
            Ok(()) => return Ok(candidate),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let reusable = fs::symlink_metadata(&candidate)
                    .map(|m| m.is_dir())
                    .unwrap_or(false)
                    && is_empty_dir(&candidate)?;
                if reusable {
                    return Ok(candidate);
                }
            }
            Err(e) => return Err(IoError::io("create directory", &candidate, e)),
        }
    }
    Err(IoError::NoFreeOutputDir {
        base: base.to_path_buf(),
        name: name.to_string(),
    })
}

/// Whether `dir` (an existing directory) has no entries.
fn is_empty_dir(dir: &Path) -> Result<bool, IoError> {
    let mut entries = fs::read_dir(dir).map_err(|e| IoError::io("read directory", dir, e))?;
    Ok(entries.next().is_none())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_support::unique_temp_dir;

    #[test]
    fn default_never_overwrites() {
        let base = unique_temp_dir("outdir-default");
        let first = prepare_output_dir(None, &base, "drop", false).unwrap();
        assert_eq!(first, base.join("drop"));
        assert!(first.join("frames").is_dir());

        // `drop` now holds frames/, so it is not empty: next is drop-2.
        let second = prepare_output_dir(None, &base, "drop", false).unwrap();
        assert_eq!(second, base.join("drop-2"));
        fs::write(second.join("summary.json"), b"{}").unwrap();
        let third = prepare_output_dir(None, &base, "drop", false).unwrap();
        assert_eq!(third, base.join("drop-3"));
        // Nothing in the earlier directories was touched.
        assert_eq!(fs::read(second.join("summary.json")).unwrap(), b"{}");

        // An existing empty directory is reused; a plain file is skipped.
        fs::create_dir(base.join("other")).unwrap();
        let reused = prepare_output_dir(None, &base, "other", false).unwrap();
        assert_eq!(reused, base.join("other"));
        fs::write(base.join("file"), b"x").unwrap();
        let skipped = prepare_output_dir(None, &base, "file", false).unwrap();
        assert_eq!(skipped, base.join("file-2"));
        assert_eq!(fs::read(base.join("file")).unwrap(), b"x");
        fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn default_base_is_created() {
        let root = unique_temp_dir("outdir-base");
        let base = root.join("runs").join("deep");
        let dir = prepare_output_dir(None, &base, "a", false).unwrap();
        assert_eq!(dir, base.join("a"));
        assert!(dir.join("frames").is_dir());
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn bad_run_names_are_rejected() {
        let base = unique_temp_dir("outdir-names");
        for bad in ["", ".", "..", "a/b", "a\\b"] {
            let err = prepare_output_dir(None, &base, bad, false).unwrap_err();
            assert!(matches!(err, IoError::InvalidRunName { .. }), "{bad:?}");
        }
        assert_eq!(fs::read_dir(&base).unwrap().count(), 0);
        fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn requested_missing_or_empty_is_used() {
        let root = unique_temp_dir("outdir-req");
        let missing = root.join("new").join("out");
        let dir = prepare_output_dir(Some(&missing), &root, "unused", false).unwrap();
        assert_eq!(dir, missing);
        assert!(missing.join("frames").is_dir());

        let empty = root.join("empty");
        fs::create_dir(&empty).unwrap();
        let dir = prepare_output_dir(Some(&empty), &root, "unused", false).unwrap();
        assert_eq!(dir, empty);
        assert!(empty.join("frames").is_dir());
        assert!(!root.join("unused").exists());
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn requested_non_empty_without_force_errors() {
        let root = unique_temp_dir("outdir-noforce");
        let out = root.join("out");
        fs::create_dir(&out).unwrap();
        fs::write(out.join("summary.json"), b"{}").unwrap();
        let err = prepare_output_dir(Some(&out), &root, "x", false).unwrap_err();
        assert!(matches!(err, IoError::OutputDirNotEmpty { .. }));
        let msg = err.to_string();
        assert!(msg.contains(&out.display().to_string()), "{msg}");
        assert!(msg.contains("--force") && msg.contains("--out"), "{msg}");
        // Nothing was removed or created.
        assert!(out.join("summary.json").is_file());
        assert!(!out.join("frames").exists());
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn force_removes_only_nureru_outputs() {
        let root = unique_temp_dir("outdir-force");
        let out = root.join("out");
        fs::create_dir_all(out.join("frames")).unwrap();
        fs::create_dir_all(out.join("plots").join("sub")).unwrap();
        fs::create_dir_all(out.join("notes")).unwrap();
        fs::create_dir_all(out.join("meshes")).unwrap();
        fs::create_dir_all(out.join("render")).unwrap();
        for f in ["summary.json", "series.csv", "run.pvd", "report.html"] {
            fs::write(out.join(f), b"old").unwrap();
        }
        fs::write(out.join("render").join("r.png"), b"old").unwrap();
        fs::write(out.join("frames").join("frame_000000.vtu"), b"old").unwrap();
        fs::write(out.join("plots").join("sub").join("p.svg"), b"old").unwrap();
        fs::write(out.join("my-notes.txt"), b"keep me").unwrap();
        fs::write(out.join("notes").join("n.md"), b"keep me too").unwrap();
        fs::write(out.join("summary.json.bak"), b"keep").unwrap();
        fs::create_dir_all(out.join("run.pvd.d")).unwrap();

        let dir = prepare_output_dir(Some(&out), &root, "x", true).unwrap();
        assert_eq!(dir, out);
        for gone in [
            "summary.json",
            "series.csv",
            "run.pvd",
            "report.html",
            "plots",
            "meshes",
            "render",
        ] {
            assert!(!out.join(gone).exists(), "{gone} should be removed");
        }
        // frames/ was removed and recreated empty.
        assert!(out.join("frames").is_dir());
        assert_eq!(fs::read_dir(out.join("frames")).unwrap().count(), 0);
        assert_eq!(fs::read(out.join("my-notes.txt")).unwrap(), b"keep me");
        assert_eq!(
            fs::read(out.join("notes").join("n.md")).unwrap(),
            b"keep me too"
        );
        assert_eq!(fs::read(out.join("summary.json.bak")).unwrap(), b"keep");
        assert!(out.join("run.pvd.d").is_dir());
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn force_keeps_a_directory_named_like_an_output_file() {
        let root = unique_temp_dir("outdir-dirfile");
        let out = root.join("out");
        fs::create_dir_all(out.join("summary.json")).unwrap();
        fs::write(out.join("summary.json").join("inner.txt"), b"user").unwrap();
        prepare_output_dir(Some(&out), &root, "x", true).unwrap();
        assert_eq!(
            fs::read(out.join("summary.json").join("inner.txt")).unwrap(),
            b"user"
        );
        fs::remove_dir_all(&root).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn force_does_not_follow_symlinks() {
        let root = unique_temp_dir("outdir-link");
        let precious = root.join("precious");
        fs::create_dir(&precious).unwrap();
        fs::write(precious.join("data.bin"), b"precious").unwrap();
        let out = root.join("out");
        fs::create_dir(&out).unwrap();
        std::os::unix::fs::symlink(&precious, out.join("frames")).unwrap();

        prepare_output_dir(Some(&out), &root, "x", true).unwrap();
        assert_eq!(fs::read(precious.join("data.bin")).unwrap(), b"precious");
        assert!(out.join("frames").is_dir());
        assert!(
            !fs::symlink_metadata(out.join("frames"))
                .unwrap()
                .is_symlink()
        );
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn requested_file_is_not_a_directory() {
        let root = unique_temp_dir("outdir-file");
        let file = root.join("f");
        fs::write(&file, b"x").unwrap();
        let err = prepare_output_dir(Some(&file), &root, "x", true).unwrap_err();
        assert!(matches!(err, IoError::NotADirectory { .. }));
        assert!(err.to_string().contains(&file.display().to_string()));
        assert_eq!(fs::read(&file).unwrap(), b"x");
        fs::remove_dir_all(&root).unwrap();
    }
}
