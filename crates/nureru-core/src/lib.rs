//! The physics core of nureru (濡れる): MPS particles, the weight function and lattice
//! constants, neighbour search, the discrete operators, free-surface detection, the pressure
//! step, the surface-tension and wetting models, and the time step of docs/method.md §4.
//!
//! It reads no scenario file and writes no output: the `nureru` crate builds a
//! [`step::Setup`] from a scenario and runs it. Modules are layered, bottom first
//! (docs/layout.md; `tests/architecture.rs` holds every import to it): particles, kernel,
//! reduce, cap, interrupt → neighbors, operators → pressure, free_surface → models → step.
//! Equation numbers are the paper's; docs/method.md explains each as implemented.
#![warn(missing_docs)]

pub mod cap;
pub mod free_surface;
pub mod interrupt;
pub mod kernel;
pub mod models;
pub mod neighbors;
pub mod operators;
pub mod particles;
pub mod pressure;
pub mod reduce;
pub mod step;
#[cfg(test)]
mod test_rng;
