//! A built-in scenario's description that quotes its particle count quotes what a run has
//! (issue 28, defect 9: `glass-coarse` said 620, runs have 687).

use nureru::scenario::builtin;

/// The number N of the first "(N particles)" in `text` (commas allowed).
fn quoted_count(text: &str) -> Option<usize> {
    let before = text
        .split(" particles)")
        .next()
        .filter(|b| b.len() < text.len())?;
    let n = before.rsplit('(').next()?;
    n.replace(',', "").parse().ok()
}

#[test]
fn quoted_particle_counts_match_the_built_geometry() {
    assert_eq!(quoted_count("a drop (2,222 particles) on"), Some(2222));
    assert_eq!(quoted_count("no count here"), None);
    let mut checked = 0;
    for (name, _) in builtin::SCENARIOS {
        let sc = builtin::load(name, &[]).unwrap();
        let Some(quoted) = quoted_count(&sc.description) else {
            continue;
        };
        let sim = nureru::run::simulation(&sc).unwrap();
        assert_eq!(sim.particles.n_fluid(), quoted, "{name}");
        checked += 1;
    }
    assert!(
        checked >= 3,
        "only {checked} scenarios quote their particle count"
    );
}
