//! The files `nureru` writes into an output directory, by exact name or numbered pattern,
//! and their removal for `--force`.
//!
//! `--force` deletes a file only when its name is one `nureru` writes in that place
//! ([`is_nureru_file`]); a user's notes, figures or subdirectories next to them, even inside
//! `frames/`, `plots/`, `meshes/` or `render/`, are left alone. A subdirectory is removed
//! only when nothing is left in it.

use std::fs;
use std::path::Path;

use super::IoError;

/// A file name `nureru` writes.
#[derive(Debug, Clone, Copy)]
enum Name {
    /// Exactly this name.
    Exact(&'static str),
    /// `PREFIX` + at least six decimal digits + `SUFFIX` (e.g. `fluid_000012.vtu`).
    Numbered(&'static str, &'static str),
}

impl Name {
    fn matches(self, name: &str) -> bool {
        match self {
            Name::Exact(n) => name == n,
            Name::Numbered(prefix, suffix) => name
                .strip_prefix(prefix)
                .and_then(|rest| rest.strip_suffix(suffix))
                .is_some_and(|digits| {
                    digits.len() >= 6 && digits.bytes().all(|b| b.is_ascii_digit())
                }),
        }
    }
}

/// Files at the top of an output directory (run, report and sweep outputs).
const TOP: &[Name] = &[
    Name::Exact("summary.json"),
    Name::Exact("scenario.toml"),
    Name::Exact("series.csv"),
    Name::Exact("run.pvd"),
    Name::Exact("report.html"),
    Name::Exact("sweep.csv"),
    Name::Exact("sweep.md"),
    Name::Exact("sweep.png"),
];

/// Files of `frames/` (`run::Frames`).
const FRAMES: &[Name] = &[
    Name::Exact("solid.vtu"),
    Name::Numbered("solid_", ".vtu"),
    Name::Numbered("fluid_", ".vtu"),
];

/// Files of `plots/` (`plot::plot_run`).
const PLOTS: &[Name] = &[
    Name::Exact("contact_angle.png"),
    Name::Exact("kinetic_energy.png"),
    Name::Exact("energy_budget.png"),
    Name::Exact("max_speed.png"),
    Name::Exact("ppe_iterations.png"),
    Name::Exact("ms_per_step.png"),
];

/// Files of `meshes/` (`mesh::run::write_frame_mesh`).
const MESHES: &[Name] = &[
    Name::Numbered("fluid_", ".ply"),
    Name::Numbered("fluid_", ".obj"),
];

/// Files of `render/` (`render::run`, one per view: side, oblique, top).
const RENDER: &[Name] = &[
    Name::Numbered("side_", ".png"),
    Name::Numbered("oblique_", ".png"),
    Name::Numbered("top_", ".png"),
    Name::Exact("side.gif"),
    Name::Exact("oblique.gif"),
    Name::Exact("top.gif"),
];

/// The subdirectories `nureru` writes into and the names it writes there.
const SUBDIRS: &[(&str, &[Name])] = &[
    ("frames", FRAMES),
    ("plots", PLOTS),
    ("meshes", MESHES),
    ("render", RENDER),
];

/// Strip the temporary-file decoration of [`super::write_atomic`]
/// (`.NAME.PID.N.tmp`), returning `NAME`.
fn temp_target(name: &str) -> Option<&str> {
    let inner = name.strip_prefix('.')?.strip_suffix(".tmp")?;
    let (rest, n) = inner.rsplit_once('.')?;
    let (target, pid) = rest.rsplit_once('.')?;
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    (digits(n) && digits(pid) && !target.is_empty()).then_some(target)
}

/// Whether `name` is a file `nureru` writes among `names`, or a temporary file a killed
/// write of one left behind.
fn is_nureru_file(names: &[Name], name: &str) -> bool {
    let target = temp_target(name).unwrap_or(name);
    names.iter().any(|n| n.matches(target))
}

/// Remove the files of `dir` that `names` lists. Directories are never removed here; a
/// symbolic link with a listed name is removed itself (never followed).
fn remove_listed(dir: &Path, names: &[Name]) -> Result<(), IoError> {
    let entries = fs::read_dir(dir).map_err(|e| IoError::io("read directory", dir, e))?;
    for entry in entries {
        let entry = entry.map_err(|e| IoError::io("read directory", dir, e))?;
        let Some(name) = entry.file_name().to_str().map(str::to_owned) else {
            continue;
        };
        if !is_nureru_file(names, &name) {
            continue;
        }
        let path = entry.path();
        let ty = entry
            .file_type()
            .map_err(|e| IoError::io("inspect", &path, e))?;
        if ty.is_file() || ty.is_symlink() {
            fs::remove_file(&path).map_err(|e| IoError::io("remove", &path, e))?;
        }
    }
    Ok(())
}

/// Delete `nureru`'s own outputs from `dir`, and nothing else: the listed top-level files,
/// the listed files inside each output subdirectory, then each such subdirectory if it is
/// left empty. A symbolic link in place of a subdirectory is removed (its target is never
/// entered).
pub(crate) fn remove_previous_outputs(dir: &Path) -> Result<(), IoError> {
    remove_listed(dir, TOP)?;
    for (sub, names) in SUBDIRS {
        let path = dir.join(sub);
        let meta = match fs::symlink_metadata(&path) {
            Ok(meta) => meta,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
            Err(e) => return Err(IoError::io("inspect", &path, e)),
        };
        if meta.file_type().is_symlink() {
            fs::remove_file(&path).map_err(|e| IoError::io("remove", &path, e))?;
        } else if meta.is_dir() {
            remove_listed(&path, names)?;
            // Only an empty directory goes; one holding a user's file stays.
            let _ = fs::remove_dir(&path);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_match_exactly() {
        assert!(is_nureru_file(FRAMES, "fluid_000000.vtu"));
        assert!(is_nureru_file(FRAMES, "fluid_1234567.vtu"));
        assert!(is_nureru_file(FRAMES, "solid.vtu"));
        assert!(is_nureru_file(FRAMES, ".fluid_000003.vtu.4242.7.tmp"));
        assert!(!is_nureru_file(FRAMES, "fluid_00001.vtu"));
        assert!(!is_nureru_file(FRAMES, "fluid_00000a.vtu"));
        assert!(!is_nureru_file(FRAMES, "fluid_000000.vtu.bak"));
        assert!(!is_nureru_file(FRAMES, "my_notes.txt"));
        assert!(!is_nureru_file(FRAMES, ".my_notes.txt.1.2.tmp"));
        assert!(!is_nureru_file(PLOTS, "my_figure.png"));
        assert!(is_nureru_file(PLOTS, "contact_angle.png"));
        assert!(is_nureru_file(RENDER, "side_000010.png"));
        assert!(is_nureru_file(RENDER, "top.gif"));
        assert!(!is_nureru_file(RENDER, "paper_fig.png"));
        assert!(is_nureru_file(MESHES, "fluid_000002.obj"));
        assert!(!is_nureru_file(TOP, "summary.json.bak"));
    }
}
