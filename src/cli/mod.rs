//! The command line's own pieces beside `main.rs`: the arguments of `nureru mesh` and
//! `nureru render`. The library under them takes plain values.

pub mod mesh;
pub mod render;
