//! nureru (濡れる, "to get wet"): MPS simulation of liquid droplets on solid surfaces.
//!
//! Layers follow DESIGN.md: scenario → geometry → particles → neighbors → kernel →
//! operators → pressure → models → step → measure → io → run (CLI in `main.rs`).
//! Equation numbers refer to METHOD.md.
#![warn(missing_docs)]

pub mod calibrate;
pub mod free_surface;
pub mod geometry;
pub mod interrupt;
pub mod io;
pub mod kernel;
pub mod measure;
pub mod mesh;
pub mod models;
pub mod neighbors;
pub mod operators;
pub mod oscillation;
pub mod particles;
pub mod plot;
pub mod pressure;
pub mod reduce;
pub mod render;
pub mod report;
pub mod run;
pub mod scenario;
pub mod stability;
pub mod step;
pub mod sweep;
#[cfg(test)]
mod test_rng;
