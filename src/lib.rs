//! nureru (濡れる, "to get wet"): MPS simulation of liquid droplets on solid surfaces.
//!
//! The product around the physics core `nureru_core` (crates/nureru-core, re-exported
//! below): scenarios, geometry, runs with their outputs, measurements, sweeps, meshes,
//! plots, pictures and reports. Modules are layered, bottom first (docs/layout.md;
//! `tests/architecture.rs` holds every import to it): the core's particles … step, then io →
//! mesh, plot → report → render → scenario → geometry → stability → measure → run →
//! calibrate → oscillation, sweep (the CLI in `main.rs`). The step receives built components
//! (`step::Setup`); `run::simulation` builds them from a scenario.
//! Equation numbers are the paper's; docs/method.md explains each as implemented.
#![warn(missing_docs)]

// The physics core, re-exported so that `nureru::step`, `nureru::models`, … name it.
pub use nureru_core::{
    cap, free_surface, interrupt, kernel, models, neighbors, operators, particles, pressure,
    reduce, step,
};

pub mod calibrate;
pub mod geometry;
pub mod io;
pub mod measure;
pub mod mesh;
pub mod oscillation;
pub mod plot;
pub mod render;
pub mod report;
pub mod run;
pub mod scenario;
pub mod stability;
pub mod sweep;
