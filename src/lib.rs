//! nureru (濡れる, "to get wet"): MPS simulation of liquid droplets on solid surfaces.
//!
//! Modules are layered, bottom first (docs/layout.md; `tests/architecture.rs` holds every
//! import to it): particles, kernel, reduce, io, cap, interrupt → neighbors, operators, mesh →
//! pressure, free_surface, plot → models, report → render → scenario → geometry → stability →
//! step → measure → run → calibrate → oscillation, sweep (the CLI in `main.rs`).
//! Equation numbers are the paper's; docs/method.md explains each as implemented.
#![warn(missing_docs)]

pub mod calibrate;
pub mod cap;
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
