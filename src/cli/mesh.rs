//! Command-line arguments of `nureru mesh` (flattened into the binary's clap parser).

use nureru::mesh::{FrameSel, MeshParams, mesh_run};
use std::path::PathBuf;

/// Frame choice shared by `nureru mesh` and `nureru render`.
#[derive(Debug, Clone, clap::Args)]
pub struct FrameArgs {
    /// Frame number (the NNNNNN of frames/fluid_NNNNNN.vtu); default: the last frame.
    #[arg(long, conflicts_with = "all")]
    pub frame: Option<u64>,
    /// Every frame of the run.
    #[arg(long)]
    pub all: bool,
}

impl FrameArgs {
    /// The selection, with `default` when neither flag is given.
    pub fn sel(&self, default: FrameSel) -> FrameSel {
        match (self.frame, self.all) {
            (Some(n), _) => FrameSel::One(n),
            (None, true) => FrameSel::All,
            (None, false) => default,
        }
    }
}

/// `nureru mesh RUN_DIR`: liquid surface meshes to RUN_DIR/meshes/fluid_NNNNNN.{ply,obj}.
#[derive(Debug, Clone, clap::Args)]
pub struct MeshArgs {
    /// Output directory of `nureru run`.
    pub run_dir: PathBuf,
    /// Which frames.
    #[command(flatten)]
    pub frames: FrameArgs,
    /// Particle radius in metres (default l0/2).
    #[arg(long)]
    pub radius: Option<f64>,
    /// Kernel compact support in particle radii (default 4).
    #[arg(long)]
    pub smoothing: Option<f64>,
    /// Iso value of the fill field (default: the flat-lattice face value, 0.586).
    #[arg(long)]
    pub iso: Option<f64>,
    /// Marching-cubes cell in particle radii (default 0.5).
    #[arg(long)]
    pub cube: Option<f64>,
    /// Laplacian smoothing iterations (default 0).
    #[arg(long)]
    pub smooth_iterations: Option<usize>,
}

impl MeshArgs {
    /// Mesh the frames and print the written paths.
    pub fn run(&self) -> anyhow::Result<()> {
        let params = MeshParams {
            radius: self.radius,
            smoothing: self.smoothing,
            iso: self.iso,
            cube: self.cube,
            smooth_iterations: self.smooth_iterations,
        };
        for p in mesh_run(&self.run_dir, self.frames.sel(FrameSel::Last), &params)? {
            println!("{}", p.display());
        }
        Ok(())
    }
}
