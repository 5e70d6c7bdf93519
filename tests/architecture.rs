//! The house stays acyclic: every `crate::` path in `src/` points down the declared layer
//! order (docs/layout.md), never up or sideways, so no import cycle between modules can form.

use std::collections::BTreeMap;
use std::path::Path;

/// Top-level modules of `src/`, bottom layer first. A module may use the modules of lower
/// layers only. (The command line, `main.rs`, sits above all and uses the crate by name.)
const LAYERS: &[&[&str]] = &[
    // The physics core (crates/nureru-core). Data and leaf utilities: particles, the weight
    // function, reductions, caps, the interrupt flag.
    &[
        "particles",
        "kernel",
        "reduce",
        "test_rng",
        "cap",
        "interrupt",
    ],
    // Neighbour search, discrete operators.
    &["neighbors", "operators"],
    // The pressure step, free-surface detection.
    &["pressure", "free_surface"],
    // Physics models and materials, with the register of wetting models.
    &["models"],
    // The time step: it receives built components (particles, settings, models), never
    // the scenario.
    &["step"],
    // The product (src/). File formats; surface reconstruction and plots of files; reports
    // of runs, then their pictures.
    &["io"],
    &["mesh", "plot"],
    &["report"],
    &["render"],
    // The scenario: the description of a run, read and checked.
    &["scenario"],
    // What is built from a scenario before stepping.
    &["geometry"],
    &["stability"],
    &["measure"],
    &["run"],
    &["calibrate"],
    &["oscillation", "sweep"],
    // The command line's own modules beside main.rs (the binary).
    &["cli"],
];

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

/// The source of a file without its `#[cfg(test)]` tail and its comments.
fn code(text: &str) -> String {
    let body = text.split("#[cfg(test)]").next().unwrap_or("");
    body.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The identifier at the start of `s`.
fn ident(s: &str) -> String {
    s.trim_start()
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect()
}

/// The crate modules a file's code names: `crate::x` paths in `use` lines or inline, and
/// each first name of a group `crate::{x::…, y, …}`.
fn used_modules(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("crate::") {
        rest = &rest[at + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // Split the group at its top-level commas.
            let (mut depth, mut start) = (0usize, 0usize);
            for (i, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        out.push(ident(&group[start..i]));
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        out.push(ident(&group[start..i]));
                        start = i + 1;
                    }
                    _ => {}
                }
            }
        } else {
            out.push(ident(rest));
        }
    }
    out.retain(|n| !n.is_empty());
    out
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).expect("src/ readable").flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The source roots: the physics core's crate, then the product's. The product names the
/// core's modules through its re-exports (`crate::step`, …), so one layer order covers both.
fn roots() -> [std::path::PathBuf; 2] {
    let top = Path::new(env!("CARGO_MANIFEST_DIR"));
    [top.join(CORE).join("src"), top.join("src")]
}

/// The physics core's crate directory.
const CORE: &str = "crates/nureru-core";

/// The core's top layer: everything the core holds sits at or below it.
const CORE_TOP: &str = "step";

#[test]
fn every_import_points_down_the_layer_order() {
    let mut wrong: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut seen = 0;
    for src in roots() {
        let mut files = Vec::new();
        rust_files(&src, &mut files);
        files.sort();
        seen += scan(&src, &files, &mut wrong);
    }
    assert!(
        seen > 100,
        "only {seen} crate paths found: is the scan broken?"
    );
    assert!(
        wrong.is_empty(),
        "imports against the layer order (module layer must be lower): {wrong:#?}"
    );
}

/// Check every `crate::` path of `files` (below `src`); returns how many were read.
fn scan(
    src: &Path,
    files: &[std::path::PathBuf],
    wrong: &mut BTreeMap<String, Vec<String>>,
) -> usize {
    let mut seen = 0;
    for f in files {
        let rel = f
            .strip_prefix(src)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let name = rel.rsplit('/').next().unwrap();
        // Unit-test files (`tests.rs`, `*_tests.rs`) are compiled under cfg(test) only.
        if matches!(rel.as_str(), "lib.rs" | "main.rs")
            || name == "tests.rs"
            || name.ends_with("_tests.rs")
        {
            continue;
        }
        let module = rel.split('/').next().unwrap().trim_end_matches(".rs");
        let own = layer_of(module)
            .unwrap_or_else(|| panic!("src/{rel}: module `{module}` is in no layer"));
        let text = std::fs::read_to_string(f).unwrap();
        for used in used_modules(&code(&text)) {
            seen += 1;
            if used == module {
                continue;
            }
            let layer = layer_of(&used)
                .unwrap_or_else(|| panic!("src/{rel} uses `{used}`, which is in no layer"));
            if layer >= own {
                wrong
                    .entry(format!("{}/{rel}", src.display()))
                    .or_default()
                    .push(used);
            }
        }
    }
    seen
}

/// Every top-level module has a layer (a new module must be placed), and the core's
/// modules sit at or below the core's top layer, the product's above it.
#[test]
fn every_module_has_a_layer() {
    let top = layer_of(CORE_TOP).unwrap();
    for (k, src) in roots().iter().enumerate() {
        for e in std::fs::read_dir(src).unwrap().flatten() {
            let name = e
                .file_name()
                .to_string_lossy()
                .trim_end_matches(".rs")
                .to_string();
            if name == "lib" || name == "main" {
                continue;
            }
            let layer = layer_of(&name);
            assert!(layer.is_some(), "{}/{name} is in no layer", src.display());
            let in_core = layer.unwrap() <= top;
            assert_eq!(
                in_core,
                k == 0,
                "{}/{name}: core or product?",
                src.display()
            );
        }
    }
}

/// The physics core is built without the command line, the output formats, the pictures
/// and the surface reconstruction: its manifest names none of their crates.
#[test]
fn the_core_depends_on_no_command_line_or_output_crate() {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(CORE)
        .join("Cargo.toml");
    let text = std::fs::read_to_string(manifest).unwrap();
    let table: toml::Table = toml::from_str(&text).unwrap();
    let deps = table["dependencies"].as_table().unwrap();
    assert!(deps.contains_key("rayon") && deps.contains_key("nalgebra"));
    for banned in [
        "clap",
        "anyhow",
        "plotters",
        "vtkio",
        "splashsurf_lib",
        "indicatif",
        "ctrlc",
    ] {
        assert!(!deps.contains_key(banned), "the core depends on {banned}");
    }
}

/// The scan reads plain paths, groups and inline paths, and skips comments.
#[test]
fn the_scan_reads_paths_and_groups() {
    let text = "use crate::step::Simulation;\nuse crate::{kernel::{Radii, weight}, io};\n\
                // crate::run is only a comment\nlet x = crate::measure::cap_volume(1.0, 2.0);";
    assert_eq!(
        used_modules(&code(text)),
        ["step", "kernel", "io", "measure"]
    );
}

/// The command line is a thin layer: in the product's library, no source outside `main.rs`
/// and `src/cli/` names clap (the library takes plain values, e.g. `sweep::SweepOptions`).
#[test]
fn only_the_command_line_uses_clap() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    assert!(files.len() > 20, "{} sources", files.len());
    let cli = src.join("cli");
    for f in files {
        if f.starts_with(&cli) || f == src.join("main.rs") {
            continue;
        }
        let text = std::fs::read_to_string(&f).unwrap();
        assert!(!code(&text).contains("clap"), "{} uses clap", f.display());
    }
}

/// A clone explains itself: no source cites the method register kept outside the
/// repository (`METHOD §…`); comments cite the paper's equations and docs/method.md.
#[test]
fn sources_cite_docs_method_not_the_outside_register() {
    let mut files = Vec::new();
    for root in roots() {
        rust_files(&root, &mut files);
    }
    let mut cited = 0;
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        assert!(!text.contains("METHOD"), "{} cites METHOD", f.display());
        cited += text.matches("docs/method.md §").count();
    }
    assert!(cited > 100, "{cited} citations of docs/method.md");
}
