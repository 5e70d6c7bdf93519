//! The pre-run time-step check (issue 28, defect 6): the surface-force limit
//! dt <= 0.25 sqrt(l0 / a_s), a_s = 2 pi gamma / (rho l0^2), refuses the time steps that
//! blow the `glass-coarse` drop up (3e-5 s diverged at step 135, 4.5e-5 at 118, 6e-5 at 37,
//! 8e-5 at 5; docs/known-problems.md), while every built-in scenario at its own dt and every
//! case `nureru sweep` makes pass it.

mod common;

use common::{assert_refused, nureru, scratch};
use nureru::scenario::{Scenario, builtin};
use nureru::stability;

/// The smallest limit over dt of a scenario (its margin), and that limit's name.
fn margin(sc: &Scenario) -> (f64, &'static str) {
    let limits = nureru::run::stability_limits(sc);
    let tight = limits
        .iter()
        .min_by(|a, b| a.dt_max_s.total_cmp(&b.dt_max_s))
        .expect("a limit");
    (tight.dt_max_s / sc.numerics.dt, tight.name)
}

#[test]
fn the_surface_force_limit_of_glass_coarse_is_0_25_of_brackbill() {
    let sc = builtin::load("glass-coarse", &[]).unwrap();
    let limits = nureru::run::stability_limits(&sc);
    let get = |name: &str| {
        limits
            .iter()
            .find(|l| l.name == name)
            .unwrap_or_else(|| panic!("no {name} limit in {limits:?}"))
            .dt_max_s
    };
    // rho = 1000 kg/m^3, gamma = 0.0728 N/m, l0 = 0.15 mm: sqrt(rho l0^3 / (2 pi gamma)).
    let brackbill = (1000.0 * 1.5e-4f64.powi(3) / (2.0 * std::f64::consts::PI * 0.0728)).sqrt();
    assert!((get("capillary") / brackbill - 1.0).abs() < 1e-3);
    let force = get("surface-force");
    assert!((force / (0.25 * brackbill) - 1.0).abs() < 1e-3, "{force:e}");
    // The measured stability boundary lies between 2e-5 (runs to equilibrium) and 2.5e-5
    // (diverges at step 401): the limit must not pass the latter.
    assert!(force > 2.0e-5 && force < 2.5e-5, "{force:e}");
}

#[test]
fn every_built_in_scenario_passes_the_check_at_its_own_dt() {
    for (name, _) in builtin::SCENARIOS {
        let sc = builtin::load(name, &[]).unwrap();
        let limits = nureru::run::stability_limits(&sc);
        stability::check(&sc, &limits, false)
            .unwrap_or_else(|e| panic!("{name} at its own dt is refused: {e}"));
        let (m, which) = margin(&sc);
        println!(
            "{name:<16} dt {:.3e} s  margin {m:.2} ({which})",
            sc.numerics.dt
        );
        assert!(m >= 1.1, "{name}: margin {m:.3} to the {which} limit");
    }
}

#[test]
fn every_sweep_case_passes_the_check() {
    use nureru::sweep::{Start, scenario_text};
    let angles = [
        30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0,
    ];
    // The paper's spacing, --coarse, and both ends of the --l0 range.
    for l0 in [1e-4, 1.5e-4, 5e-5, 5e-4] {
        for model in ["natsume", "kondo"] {
            for start in [Start::Hemisphere, Start::Young] {
                for theta in angles {
                    let text = scenario_text(model, theta, l0, 1.0, start);
                    let sc = Scenario::from_toml(&text, "case.toml").expect("case");
                    let limits = nureru::run::stability_limits(&sc);
                    stability::check(&sc, &limits, false).unwrap_or_else(|e| {
                        panic!("sweep {model} {theta} at l0 = {l0:e} is refused: {e}")
                    });
                    let (m, which) = margin(&sc);
                    assert!(
                        m >= 1.1,
                        "{model} {theta} l0 {l0:e}: margin {m:.3} ({which})"
                    );
                }
            }
        }
    }
}

#[test]
fn glass_coarse_time_steps_that_diverge_are_refused_naming_the_surface_force_limit() {
    let dir = scratch("stability-glass");
    for dt in ["3e-5", "4.5e-5", "6e-5", "8e-5"] {
        let out = dir.join("out");
        let set = format!("numerics.dt={dt}");
        let r = nureru(
            &dir,
            &[
                "run",
                "glass-coarse",
                "--set",
                &set,
                "--out",
                out.to_str().unwrap(),
                "-q",
            ],
        );
        let err = assert_refused(
            r,
            &[
                &format!("numerics.dt = {dt} s"),
                "surface-force limit 2.147e-5 s",
                "--allow-unstable-dt",
            ],
            5.0,
        );
        assert!(!out.exists(), "{dt}: an output directory was made: {err}");
    }
    // 2e-5 s, which the measurements found stable, is accepted.
    let sc = builtin::load("glass-coarse", &["numerics.dt=2e-5".to_string()]).unwrap();
    stability::check(&sc, &nureru::run::stability_limits(&sc), false).expect("2e-5 passes");
    std::fs::remove_dir_all(&dir).unwrap();
}
