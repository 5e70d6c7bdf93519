//! Rendering a run directory's frames to `RUN_DIR/render/` (PNGs and an animated GIF).

use super::{RenderOptions, Scene, View, raster::box_mesh, render};
use crate::io::vtu::read_vtu;
use crate::io::write_atomic;
use crate::mesh::run::{FrameRef, RunInfo, progress};
use crate::mesh::{FrameSel, Mesh, MeshError, MeshParams, bounds, reconstruct};
use std::path::{Path, PathBuf};

fn invalid(path: &Path, reason: impl Into<String>) -> MeshError {
    MeshError::Invalid {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

/// The solid as boxes: one box if the particles fill their bounding box on the lattice
/// (a plate), cut to the framed region's x-y extent so that the slab's edges show; else a
/// cube of side l0 per wall particle (kind 1; all particles if the file has no `kind`).
fn solid_mesh(path: &Path, l0: f64, frame: ([f64; 3], [f64; 3])) -> Result<Mesh, MeshError> {
    let data = read_vtu(path)?;
    let Some((lo, hi)) = bounds(&data.points) else {
        return Ok(Mesh::default());
    };
    let half = 0.5 * l0;
    let cells: f64 = (0..3)
        .map(|a| ((hi[a] - lo[a]) / l0).round() + 1.0)
        .product();
    if (cells - data.points.len() as f64).abs() < 0.5 {
        let (flo, fhi) = frame;
        let cut_lo = [
            (lo[0] - half).max(flo[0]),
            (lo[1] - half).max(flo[1]),
            lo[2] - half,
        ];
        let cut_hi = [
            (hi[0] + half).min(fhi[0]),
            (hi[1] + half).min(fhi[1]),
            hi[2] + half,
        ];
        if cut_lo[0] >= cut_hi[0] || cut_lo[1] >= cut_hi[1] {
            return Ok(Mesh::default());
        }
        return Ok(box_mesh(cut_lo, cut_hi));
    }
    let kind = data.ints.get("kind");
    let mut mesh = Mesh::default();
    for (i, p) in data.points.iter().enumerate() {
        if kind.is_some_and(|k| k.get(i) != Some(&1)) {
            continue;
        }
        let mut cube = box_mesh(p.map(|v| v - half), p.map(|v| v + half));
        let base = mesh.vertices.len();
        mesh.vertices.append(&mut cube.vertices);
        mesh.triangles
            .extend(cube.triangles.iter().map(|t| t.map(|k| k + base)));
    }
    Ok(mesh)
}

/// `contact_angle_half_deg` of `summary.json`, if present. No summary.json is fine (a run
/// directory put together by hand); one that is not a summary nureru writes (not UTF-8, not
/// JSON, not an object with a `status`) is an error naming the file. A killed run's summary
/// (`running`, its process gone) is read as `abandoned` ([`crate::report::read_summary`]).
fn summary_angle(dir: &Path) -> Result<Option<f64>, MeshError> {
    let path = dir.join("summary.json");
    if !path.exists() {
        return Ok(None);
    }
    let v = crate::report::read_summary(dir).map_err(|e| invalid(&path, e.to_string()))?;
    if !v.get("status").is_some_and(serde_json::Value::is_string) {
        return Err(invalid(
            &path,
            "not a nureru summary: it has no `status` string".to_string(),
        ));
    }
    Ok(v.get("contact_angle_half_deg").and_then(|a| a.as_f64()))
}

/// Bounds of the particles less the outermost 0.1 % along each axis (at least one particle
/// each side kept), so that a few splashed particles far away do not shrink the drop to a
/// dot in the picture.
fn core_bounds(points: &[[f64; 3]]) -> Option<([f64; 3], [f64; 3])> {
    if points.len() < 50 {
        return bounds(points);
    }
    let cut = points.len() / 1000;
    let mut lo = [0.0; 3];
    let mut hi = [0.0; 3];
    let mut v: Vec<f64> = Vec::with_capacity(points.len());
    for a in 0..3 {
        v.clear();
        v.extend(points.iter().map(|p| p[a]));
        let n = v.len();
        lo[a] = *v.select_nth_unstable_by(cut, f64::total_cmp).1;
        hi[a] = *v.select_nth_unstable_by(n - 1 - cut, f64::total_cmp).1;
    }
    Some((lo, hi))
}

/// Framing box: the union of the frames' core particle bounds ([`core_bounds`]), widened by 20 % sideways and
/// lowered by 30 % of the drop size so that the plate shows below the drop, and raised by
/// 30 % to leave room for the labels above it.
fn framing(run: &RunInfo, frames: &[&FrameRef]) -> Result<([f64; 3], [f64; 3]), MeshError> {
    let mut all: Option<([f64; 3], [f64; 3])> = None;
    for f in frames {
        if let Some((lo, hi)) = core_bounds(&run.fluid_positions(f)?) {
            all = Some(match all {
                None => (lo, hi),
                Some((a, b)) => (
                    std::array::from_fn(|k| a[k].min(lo[k])),
                    std::array::from_fn(|k| b[k].max(hi[k])),
                ),
            });
        }
    }
    let (lo, hi) = all.ok_or_else(|| invalid(&run.dir, "the selected frames hold no particles"))?;
    let size = (0..3).map(|a| hi[a] - lo[a]).fold(0.0, f64::max) + run.l0;
    let m = 0.2 * size;
    Ok((
        [lo[0] - m, lo[1] - m, lo[2] - 0.3 * size],
        [hi[0] + m, hi[1] + m, hi[2] + 0.3 * size],
    ))
}

/// Laplacian smoothing iterations for pictures: they damp the lattice terraces of the
/// reconstructed surface (about 3 marching-cubes cells high) several-fold while shrinking a
/// drop's volume by about 1 %.
const PICTURE_SMOOTHING: usize = 15;

struct Renderer {
    run: RunInfo,
    solid: Mesh,
    frame: ([f64; 3], [f64; 3]),
    angle: Option<f64>,
}

impl Renderer {
    fn new(run_dir: &Path, frames: &[&FrameRef], run: RunInfo) -> Result<Self, MeshError> {
        let frame = framing(&run, frames)?;
        let solid = match &run.solid {
            Some(p) => solid_mesh(p, run.l0, frame)?,
            None => Mesh::default(),
        };
        let angle = summary_angle(run_dir)?;
        Ok(Renderer {
            run,
            solid,
            frame,
            angle,
        })
    }

    fn picture(
        &self,
        f: &FrameRef,
        view: View,
        size: (u32, u32),
    ) -> Result<tiny_skia::Pixmap, MeshError> {
        let pos = self.run.fluid_positions(f)?;
        let params = MeshParams {
            smooth_iterations: Some(PICTURE_SMOOTHING),
            ..MeshParams::default()
        };
        let liquid = reconstruct(&pos, self.run.l0, &params, &f.path.display().to_string())?;
        let scene = Scene {
            liquid,
            solid: self.solid.clone(),
            frame: Some(self.frame),
            time: Some(f.time),
            gonio_skip: 1.5 * self.run.l0,
        };
        // The summary's angle belongs to the final state only.
        let last = self.run.frames.last().map(|l| l.number) == Some(f.number);
        let opt = RenderOptions {
            view,
            width: size.0,
            height: size.1,
            annotate: true,
            angle: self.angle.filter(|_| last).map(|a| (a, "θ/2")),
        };
        Ok(render(&scene, &opt)?.pixmap)
    }
}

fn render_dir(run_dir: &Path) -> Result<PathBuf, MeshError> {
    let dir = run_dir.join("render");
    std::fs::create_dir_all(&dir).map_err(|e| invalid(&dir, format!("cannot create: {e}")))?;
    Ok(dir)
}

/// Render the selected frames of a run to `RUN_DIR/render/<view>_NNNNNN.png`.
pub fn render_run(
    run_dir: &Path,
    sel: FrameSel,
    view: View,
    size: (u32, u32),
) -> Result<Vec<PathBuf>, MeshError> {
    let run = RunInfo::load(run_dir)?;
    let frames: Vec<FrameRef> = run.select(sel)?.into_iter().cloned().collect();
    let refs: Vec<&FrameRef> = frames.iter().collect();
    let r = Renderer::new(run_dir, &refs, run)?;
    let dir = render_dir(run_dir)?;
    let bar = progress(frames.len(), "rendering");
    let mut out = Vec::new();
    for f in &frames {
        let pm = r.picture(f, view, size)?;
        let path = dir.join(format!("{}_{:06}.png", view.name(), f.number));
        let png = pm
            .encode_png()
            .map_err(|e| invalid(&path, format!("PNG encoding: {e}")))?;
        write_atomic(&path, &png)?;
        out.push(path);
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(out)
}

/// Render the selected frames into one looping animated GIF, `RUN_DIR/render/<view>.gif`
/// (0.1 s per frame). Returns its path.
pub fn render_gif(
    run_dir: &Path,
    sel: FrameSel,
    view: View,
    size: (u32, u32),
) -> Result<PathBuf, MeshError> {
    let run = RunInfo::load(run_dir)?;
    let frames: Vec<FrameRef> = run.select(sel)?.into_iter().cloned().collect();
    let refs: Vec<&FrameRef> = frames.iter().collect();
    let r = Renderer::new(run_dir, &refs, run)?;
    let path = render_dir(run_dir)?.join(format!("{}.gif", view.name()));
    let (w, h) = (
        u16::try_from(size.0)
            .map_err(|_| MeshError::Input("GIF width must be below 65536".into()))?,
        u16::try_from(size.1)
            .map_err(|_| MeshError::Input("GIF height must be below 65536".into()))?,
    );
    let gif_err = |e: gif::EncodingError| invalid(&path, format!("GIF encoding: {e}"));
    let mut bytes = Vec::new();
    {
        let mut enc = gif::Encoder::new(&mut bytes, w, h, &[]).map_err(gif_err)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;
        let bar = progress(frames.len(), "animating");
        for f in &frames {
            let pm = r.picture(f, view, size)?;
            let mut rgba = pm.data().to_vec();
            let mut frame = gif::Frame::from_rgba_speed(w, h, &mut rgba, 10);
            frame.delay = 10;
            enc.write_frame(&frame).map_err(gif_err)?;
            bar.inc(1);
        }
        bar.finish_and_clear();
    }
    write_atomic(&path, &bytes)?;
    Ok(path)
}
