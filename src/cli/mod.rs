//! The command line's own pieces beside `main.rs`: the arguments of `nureru mesh`,
//! `nureru render` and `nureru sweep`. The library under them takes plain values.

pub mod mesh;
pub mod render;
pub mod sweep;
