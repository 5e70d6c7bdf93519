//! Pressure Poisson equation: Tanaka–Masunaga assembly (docs/method.md §6) into CSR and a
//! preconditioned conjugate-gradient solve with warm start.

#[cfg(feature = "amg")]
pub mod amg;
pub mod csr;
pub mod pcg;
pub mod pcg_halves;
pub mod projection;
pub mod settings;
pub mod tanaka_masunaga2010;
