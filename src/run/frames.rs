//! The frame writer of a run: `frames/solid.vtu` (`frames/solid_NNNNNN.vtu` per frame when
//! a boundary moves), `frames/fluid_NNNNNN.vtu`, `run.pvd` and, with `[output.mesh]`,
//! `meshes/`.

use super::{RunError, write_err};
use crate::io::{pvd::PvdWriter, vtu};
use crate::scenario::OutputSpec;
use crate::step::Simulation;
use std::path::{Path, PathBuf};

/// Frame writer: `frames/solid.vtu` once (or per frame when a boundary moves),
/// `frames/fluid_NNNNNN.vtu` per frame, `run.pvd`.
pub(super) struct Frames {
    dir: PathBuf,
    pvd: PvdWriter,
    fields: Vec<String>,
    count: usize,
    last: Option<f64>,
    /// `[output.mesh]` and l0, when frames are meshed during the run.
    mesh: Option<(crate::mesh::MeshParams, f64)>,
    /// zlib level of the frames (0 = uncompressed).
    zlib_level: u32,
}

impl Frames {
    pub(super) fn new(dir: &Path, sim: &Simulation, out: &OutputSpec) -> Result<Self, RunError> {
        if !sim.boundaries_move() {
            write_solid(&dir.join("frames/solid.vtu"), sim, out.zlib_level)?;
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            pvd: PvdWriter::new(dir.join("run.pvd")),
            fields: out.fields.clone(),
            count: 0,
            last: None,
            mesh: (out.mesh.clone()).map(|m| (m, sim.radii.l0)),
            zlib_level: out.zlib_level,
        })
    }

    /// `meshes/fluid_NNNNNN.{ply,obj}` of the frame just written. A surface that cannot be
    /// reconstructed (e.g. no liquid left) is reported and skipped: the run goes on; a file
    /// that cannot be written stops it like any output failure.
    fn write_mesh(
        &self,
        pts: &[[f64; 3]],
        params: &crate::mesh::MeshParams,
        l0: f64,
        frame: &str,
    ) -> Result<(), RunError> {
        use crate::mesh::{MeshError, run::write_frame_mesh};
        let dir = self.dir.join("meshes");
        std::fs::create_dir_all(&dir).map_err(write_err(&dir))?;
        match write_frame_mesh(pts, l0, params, &dir, self.count as u64, frame) {
            Ok(_) => Ok(()),
            Err(MeshError::Io(e)) => Err(e.into()),
            Err(e) => {
                eprintln!("warning: no surface mesh for {frame}: {e}");
                Ok(())
            }
        }
    }

    pub(super) fn last_time(&self) -> Option<f64> {
        self.last
    }

    pub(super) fn write(&mut self, sim: &Simulation) -> Result<(), RunError> {
        let nf = sim.particles.n_fluid();
        let p = &sim.particles;
        let pts: Vec<[f64; 3]> = p.pos[..nf].iter().map(|x| [x.x, x.y, x.z]).collect();
        let vel: Vec<[f64; 3]> = p.vel[..nf].iter().map(|x| [x.x, x.y, x.z]).collect();
        let kind: Vec<i32> = p.kind[..nf].iter().map(|k| k.code()).collect();
        let id: Vec<i32> = p.id[..nf].iter().map(|&i| i as i32).collect();
        let nd: Vec<f64> = (0..nf)
            .map(|i| sim.number_density.get(i).copied().unwrap_or(0.0))
            .collect();
        let fs: Vec<i32> = (0..nf)
            .map(|i| sim.free_surface.get(i).copied().unwrap_or(false) as i32)
            .collect();
        let class: Vec<i32> = (0..nf)
            .map(|i| sim.surface.class.get(i).map_or(-1, |c| c.code()))
            .collect();
        let alpha: Vec<f64> = (0..nf)
            .map(|i| sim.surface.alpha_ratio.get(i).copied().unwrap_or(f64::NAN))
            .collect();
        let accel: Vec<[f64; 3]> = (0..nf)
            .map(|i| {
                sim.surface
                    .accel
                    .get(i)
                    .map_or([0.0; 3], |a| [a.x, a.y, a.z])
            })
            .collect();
        let mut fields = Vec::new();
        for f in &self.fields {
            let data = match f.as_str() {
                "velocity" => vtu::FieldData::Vector(&vel),
                "pressure" => vtu::FieldData::Scalar(&p.press[..nf]),
                "number_density" => vtu::FieldData::Scalar(&nd),
                "free_surface" => vtu::FieldData::Int(&fs),
                "kind" => vtu::FieldData::Int(&kind),
                "id" => vtu::FieldData::Int(&id),
                "wetting_class" if !sim.surface.class.is_empty() => vtu::FieldData::Int(&class),
                "alpha_ratio" if !sim.surface.class.is_empty() => vtu::FieldData::Scalar(&alpha),
                "surface_acceleration" if !sim.surface.accel.is_empty() => {
                    vtu::FieldData::Vector(&accel)
                }
                _ => continue,
            };
            fields.push(vtu::Field {
                name: f.as_str(),
                data,
            });
        }
        let name = format!("frames/fluid_{:06}.vtu", self.count);
        let level = self.zlib_level;
        vtu::write_vtu_with_level(&self.dir.join(&name), &pts, &fields, level)?;
        if let Some((params, l0)) = &self.mesh {
            self.write_mesh(&pts, params, *l0, &name)?;
        }
        self.pvd.push(sim.time, name, 0)?;
        if sim.boundaries_move() {
            let solid = format!("frames/solid_{:06}.vtu", self.count);
            write_solid(&self.dir.join(&solid), sim, level)?;
            self.pvd.push(sim.time, solid, 1)?;
        } else {
            self.pvd.push(sim.time, "frames/solid.vtu", 1)?;
        }
        self.count += 1;
        self.last = Some(sim.time);
        Ok(())
    }
}

/// The solid particles (kind, id) at their current positions.
fn write_solid(path: &Path, sim: &Simulation, level: u32) -> Result<(), RunError> {
    let nf = sim.particles.n_fluid();
    let p = &sim.particles;
    let pts: Vec<[f64; 3]> = p.pos[nf..].iter().map(|x| [x.x, x.y, x.z]).collect();
    let kind: Vec<i32> = p.kind[nf..].iter().map(|k| k.code()).collect();
    let id: Vec<i32> = p.id[nf..].iter().map(|&i| i as i32).collect();
    let fields = [
        vtu::Field {
            name: "kind",
            data: vtu::FieldData::Int(&kind),
        },
        vtu::Field {
            name: "id",
            data: vtu::FieldData::Int(&id),
        },
    ];
    vtu::write_vtu_with_level(path, &pts, &fields, level)?;
    Ok(())
}
