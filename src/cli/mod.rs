//! The command line's own pieces beside `main.rs`: the arguments of `nureru mesh`,
//! `nureru render` and `nureru sweep`. The library under them takes plain values.

pub mod mesh;
pub mod render;
pub mod sweep;

/// The one of `all` whose `name` is `s`, or an error naming the `what` and the known names
/// (a clap value parser for the library's plain enums).
pub fn parse_named<T: Copy>(
    s: &str,
    all: &[T],
    name: impl Fn(T) -> &'static str,
    what: &str,
) -> Result<T, String> {
    all.iter().copied().find(|&v| name(v) == s).ok_or_else(|| {
        let names: Vec<&str> = all.iter().map(|&v| name(v)).collect();
        format!("unknown {what} `{s}`; known: {}", names.join(", "))
    })
}
