//! A run directory's frames (`run.pvd`, `scenario.toml`) and meshing them to `RUN_DIR/meshes/`.

use super::{MeshError, MeshParams, reconstruct, write_obj, write_ply};
use crate::io::vtu::read_vtu;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

/// Which frames of a run to process.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameSel {
    /// The frame with this number (the `NNNNNN` of `fluid_NNNNNN.vtu`).
    One(u64),
    /// Every fluid frame in `run.pvd`.
    All,
    /// The last fluid frame in `run.pvd`.
    Last,
}

/// One fluid frame listed in `run.pvd`.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameRef {
    /// Frame number from the file name.
    pub number: u64,
    /// Simulated time in seconds.
    pub time: f64,
    /// Path of the `.vtu` file.
    pub path: PathBuf,
}

/// What the mesh and render commands need to know about a run directory.
#[derive(Debug, Clone, PartialEq)]
pub struct RunInfo {
    /// The run directory.
    pub dir: PathBuf,
    /// Particle spacing from `scenario.toml` (`[numerics] l0`), metres.
    pub l0: f64,
    /// Fluid frames (part 0) in time order.
    pub frames: Vec<FrameRef>,
    /// The solid particle file (part 1), if the run has one.
    pub solid: Option<PathBuf>,
}

fn invalid(path: &Path, reason: impl Into<String>) -> MeshError {
    MeshError::Invalid {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

fn read_text(path: &Path) -> Result<String, MeshError> {
    std::fs::read_to_string(path).map_err(|e| invalid(path, format!("cannot read: {e}")))
}

/// Value of attribute `name` in one XML tag (attributes as nureru's PVD writer spells them).
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

impl RunInfo {
    /// Read `run.pvd` and `scenario.toml` of `dir`.
    pub fn load(dir: &Path) -> Result<Self, MeshError> {
        if !dir.is_dir() {
            return Err(invalid(
                dir,
                "not a directory (expected a `nureru run` output)",
            ));
        }
        let sc_path = dir.join("scenario.toml");
        let sc: toml::Table = read_text(&sc_path)?
            .parse()
            .map_err(|e| invalid(&sc_path, format!("not TOML: {e}")))?;
        let l0 = sc
            .get("numerics")
            .and_then(|n| n.get("l0"))
            .and_then(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
            .filter(|l| l.is_finite() && *l > 0.0)
            .ok_or_else(|| invalid(&sc_path, "no positive [numerics] l0"))?;
        let pvd = dir.join("run.pvd");
        let text = read_text(&pvd)?;
        let mut frames = Vec::new();
        let mut solid = None;
        for tag in text.split('<').filter(|t| t.starts_with("DataSet")) {
            let file = attr(tag, "file").ok_or_else(|| invalid(&pvd, "DataSet without file"))?;
            let path = dir.join(file);
            if attr(tag, "part") == Some("1") {
                solid = Some(path);
                continue;
            }
            let time: f64 = attr(tag, "timestep")
                .and_then(|t| t.parse().ok())
                .ok_or_else(|| invalid(&pvd, format!("bad timestep for {file}")))?;
            let number = Path::new(file)
                .file_stem()
                .and_then(|s| s.to_str())
                .and_then(|s| s.rsplit('_').next())
                .and_then(|n| n.parse().ok())
                .ok_or_else(|| {
                    invalid(&pvd, format!("{file} is not named like fluid_NNNNNN.vtu"))
                })?;
            frames.push(FrameRef { number, time, path });
        }
        if frames.is_empty() {
            return Err(invalid(&pvd, "lists no fluid frames"));
        }
        Ok(RunInfo {
            dir: dir.to_path_buf(),
            l0,
            frames,
            solid,
        })
    }

    /// The frames chosen by `sel`; an error names the available range for a missing number.
    pub fn select(&self, sel: FrameSel) -> Result<Vec<&FrameRef>, MeshError> {
        match sel {
            FrameSel::All => Ok(self.frames.iter().collect()),
            FrameSel::Last => Ok(self.frames.last().into_iter().collect()),
            FrameSel::One(n) => self
                .frames
                .iter()
                .find(|f| f.number == n)
                .map(|f| vec![f])
                .ok_or_else(|| {
                    invalid(
                        &self.dir.join("run.pvd"),
                        format!(
                            "no frame {n}; the run has frames {} to {}",
                            self.frames[0].number,
                            self.frames[self.frames.len() - 1].number
                        ),
                    )
                }),
        }
    }

    /// Fluid particle positions of a frame.
    pub fn fluid_positions(&self, frame: &FrameRef) -> Result<Vec<[f64; 3]>, MeshError> {
        Ok(read_vtu(&frame.path)?.points)
    }
}

/// A progress bar on stderr for `n` items (hidden for a single item or without a terminal).
pub(crate) fn progress(n: usize, what: &str) -> ProgressBar {
    if n <= 1 {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(n as u64);
    let style = ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} frames, {eta} left")
        .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_message(what.to_string());
    bar
}

/// Reconstruct the surface of `positions` (frame `number`, named `what` in errors) and write
/// `out_dir/fluid_NNNNNN.ply` and `.obj`; returns the two paths. Shared by `nureru mesh` and
/// the run's `[output.mesh]`.
pub fn write_frame_mesh(
    positions: &[[f64; 3]],
    l0: f64,
    params: &MeshParams,
    out_dir: &Path,
    number: u64,
    what: &str,
) -> Result<[PathBuf; 2], MeshError> {
    let mesh = reconstruct(positions, l0, params, what)?;
    let stem = format!("fluid_{number:06}");
    let ply = out_dir.join(format!("{stem}.ply"));
    let obj = out_dir.join(format!("{stem}.obj"));
    write_ply(&mesh, &ply)?;
    write_obj(&mesh, &obj)?;
    Ok([ply, obj])
}

/// Reconstruct the liquid surface of the selected frames and write
/// `RUN_DIR/meshes/fluid_NNNNNN.ply` and `.obj`. Returns the written paths.
pub fn mesh_run(
    run_dir: &Path,
    sel: FrameSel,
    params: &MeshParams,
) -> Result<Vec<PathBuf>, MeshError> {
    let run = RunInfo::load(run_dir)?;
    params.resolve(run.l0)?;
    let frames = run.select(sel)?;
    let out_dir = run_dir.join("meshes");
    std::fs::create_dir_all(&out_dir)
        .map_err(|e| invalid(&out_dir, format!("cannot create: {e}")))?;
    let bar = progress(frames.len(), "meshing");
    let mut written = Vec::new();
    for f in frames {
        let pos = run.fluid_positions(f)?;
        let what = f.path.display().to_string();
        written.extend(write_frame_mesh(
            &pos, run.l0, params, &out_dir, f.number, &what,
        )?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(written)
}
