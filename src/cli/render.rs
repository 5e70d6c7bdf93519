//! Command-line arguments of `nureru render` (flattened into the binary's clap parser).

use super::mesh::FrameArgs;
use nureru::mesh::FrameSel;
use nureru::render::{View, render_gif, render_run};
use std::path::PathBuf;

/// `nureru render RUN_DIR`: pictures to RUN_DIR/render/<view>_NNNNNN.png (or <view>.gif).
#[derive(Debug, Clone, clap::Args)]
pub struct RenderArgs {
    /// Output directory of `nureru run`.
    pub run_dir: PathBuf,
    /// Which frames.
    #[command(flatten)]
    pub frames: FrameArgs,
    /// Viewing direction: side, oblique or top.
    #[arg(long, default_value = "side", value_parser = parse_view)]
    pub view: View,
    /// Picture width in pixels.
    #[arg(long, default_value_t = 800)]
    pub width: u32,
    /// Picture height in pixels.
    #[arg(long, default_value_t = 600)]
    pub height: u32,
    /// Write one animated GIF of the frames (default: all frames) instead of PNGs.
    #[arg(long)]
    pub gif: bool,
}

/// `--view`: one of the names of [`View::ALL`].
fn parse_view(s: &str) -> Result<View, String> {
    super::parse_named(s, &View::ALL, View::name, "view")
}

impl RenderArgs {
    /// Render and print the written paths.
    pub fn run(&self) -> anyhow::Result<()> {
        let size = (self.width, self.height);
        if self.gif {
            let sel = self.frames.sel(FrameSel::All);
            println!(
                "{}",
                render_gif(&self.run_dir, sel, self.view, size)?.display()
            );
        } else {
            let sel = self.frames.sel(FrameSel::Last);
            for p in render_run(&self.run_dir, sel, self.view, size)? {
                println!("{}", p.display());
            }
        }
        Ok(())
    }
}
