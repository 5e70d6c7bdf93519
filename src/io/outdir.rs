//! Choosing and preparing a run's output directory.
//!
//! The rule is that `nureru` never overwrites anything it was not asked to:
//!
//! * With an explicit `--out DIR`, a missing or empty `DIR` is used as is; a
//!   non-empty one is refused unless `--force` is given, and even then only the
//!   files that `nureru` itself writes are removed, by exact name or numbered
//!   pattern ([`super::owned`]); subdirectories are never removed whole, and
//!   anything else in `DIR` is left alone. The root, the home directory and the
//!   current directory or any directory above it are refused as `DIR`.
//! * Without `--out`, the run goes to `BASE/NAME`, or to the first of
//!   `BASE/NAME-2`, `BASE/NAME-3`, ... that is missing or empty.
//!
//! In both cases a `frames/` subdirectory is created.

use std::fs;
use std::path::{Path, PathBuf};

use super::IoError;

/// Name of the frame subdirectory created inside every output directory.
pub const FRAMES_DIR: &str = "frames";

/// Highest `-N` suffix tried before giving up on finding a free default directory.
const MAX_SUFFIX: u32 = 100_000;

/// Choose, create and return the output directory of a run.
///
/// * `requested = Some(dir)`: create `dir` if missing; use it if empty; if it
///   is non-empty, return [`IoError::OutputDirNotEmpty`] unless `force`, in
///   which case only nureru's own files are deleted from it. `/`, `$HOME` and
///   the current directory or its ancestors give [`IoError::UnsafeOutputDir`].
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
    refuse_unsafe(dir)?;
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
    super::owned::remove_previous_outputs(dir)?;
    Ok(dir.to_path_buf())
}

/// Refuse an output directory whose clean-up or outputs would land among other files
/// than a run's: the file-system root, the home directory (`$HOME`), and the current
/// directory or any directory above it. A missing `dir` is none of these.
fn refuse_unsafe(dir: &Path) -> Result<(), IoError> {
    let Ok(target) = fs::canonicalize(dir) else {
        return Ok(());
    };
    let unsafe_dir = |reason: &'static str| IoError::UnsafeOutputDir {
        path: dir.to_path_buf(),
        reason,
    };
    if target.parent().is_none() {
        return Err(unsafe_dir("it is the file-system root"));
    }
    let home = std::env::var_os("HOME").and_then(|h| fs::canonicalize(h).ok());
    if home.as_deref() == Some(target.as_path()) {
        return Err(unsafe_dir("it is the home directory"));
    }
    if let Ok(cwd) = std::env::current_dir().and_then(fs::canonicalize)
        && cwd.ancestors().any(|a| a == target)
    {
        return Err(unsafe_dir(
            "it is the current directory or a directory above it",
        ));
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
        for d in ["frames", "plots/sub", "notes", "meshes", "render"] {
            fs::create_dir_all(out.join(d)).unwrap();
        }
        for f in [
            "summary.json",
            "series.csv",
            "run.pvd",
            "report.html",
            "render/side_000003.png",
            "render/top.gif",
            "frames/fluid_000000.vtu",
            "frames/solid.vtu",
            "frames/.fluid_000001.vtu.99.0.tmp",
            "plots/contact_angle.png",
            "meshes/fluid_000000.ply",
        ] {
            fs::write(out.join(f), b"old").unwrap();
        }
        let keep = [
            "my-notes.txt",
            "notes/n.md",
            "summary.json.bak",
            "frames/frame_000000.vtu",
            "plots/sub/p.svg",
        ];
        for f in keep {
            fs::write(out.join(f), b"keep").unwrap();
        }
        fs::create_dir_all(out.join("run.pvd.d")).unwrap();

        let dir = prepare_output_dir(Some(&out), &root, "x", true).unwrap();
        assert_eq!(dir, out);
        for gone in [
            "summary.json",
            "series.csv",
            "run.pvd",
            "report.html",
            "meshes",
            "render",
        ] {
            assert!(!out.join(gone).exists(), "{gone} should be removed");
        }
        // Only nureru's frames went; the user's file in frames/ stays.
        let frames: Vec<_> = fs::read_dir(out.join("frames"))
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(frames, vec![std::ffi::OsString::from("frame_000000.vtu")]);
        assert!(!out.join("plots/contact_angle.png").exists());
        for f in keep {
            assert_eq!(fs::read(out.join(f)).unwrap(), b"keep", "{f}");
        }
        assert!(out.join("run.pvd.d").is_dir());
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn root_home_and_current_directory_are_refused() {
        let cwd = std::env::current_dir().unwrap();
        let mut refused = vec![PathBuf::from("/"), cwd.clone(), PathBuf::from(".")];
        refused.extend(cwd.parent().map(Path::to_path_buf));
        if let Some(home) = std::env::var_os("HOME") {
            refused.push(PathBuf::from(home));
        }
        for dir in refused {
            let err = prepare_output_dir(Some(&dir), &cwd, "x", true).unwrap_err();
            assert!(
                matches!(err, IoError::UnsafeOutputDir { .. }),
                "{}: {err}",
                dir.display()
            );
            assert!(err.to_string().contains("refusing --out"), "{err}");
        }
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
