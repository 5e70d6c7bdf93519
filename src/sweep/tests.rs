//! Unit tests of the sweep: bad overrides, static angles, the Young-angle start, each
//! model's core.

use super::*;

/// A bad `--set` names its key and stops the sweep before the output directory exists;
/// a key one of the models ignores says how to sweep it.
#[test]
fn a_bad_override_stops_the_sweep_before_writing() {
    let out = std::env::temp_dir().join(format!("nureru-sweep-set-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let args = SweepOptions {
        l0: Some(COARSE_L0),
        angles: vec![30.0],
        models: vec!["natsume".into()],
        jobs: 1,
        end_time: 0.01,
        out: Some(out.clone()),
        ..SweepOptions::default()
    };
    // The sweep's error for `models` and one `--set`; nothing may have been written.
    let err = |models: &[&str], set: &str| {
        let a = SweepOptions {
            models: models.iter().map(|m| m.to_string()).collect(),
            set: vec![set.into()],
            ..args.clone()
        };
        let e = format!("{:#}", run_sweep(&a).expect_err(set));
        assert!(!out.exists(), "{} was created", out.display());
        e
    };
    // A value the model reads but cannot take: its key, and no hint.
    let e = err(&["natsume"], "wetting.heaviside_width=0");
    assert!(
        e.contains("wetting.heaviside_width") && !e.contains("--models"),
        "{e}"
    );
    // A key only natsume reads, swept with both models: the error says to use --models.
    let e = err(&["natsume", "kondo"], "wetting.heaviside_width=0.864");
    assert!(
        e.contains("wetting.heaviside_width") && e.contains("--models"),
        "{e}"
    );
    // An unknown key is a typo, not a key of the other model: no hint.
    let e = err(&["kondo"], "wetting.heaviside_widht=0.864");
    assert!(
        e.contains("heaviside_widht") && !e.contains("--models"),
        "{e}"
    );
}

/// Every case gets its model's static angle, in case order, at the drop's resolution
/// (coarse, R = 6.7 l0: kondo 50.8° and 85.0° on the 60° and 90° solids, natsume 42.5° and
/// 47.6°, measured); a `wetting.contact_angle_deg` override is the angle the `kondo`
/// forces are built for.
#[test]
fn each_case_gets_its_models_static_angle() {
    let models = vec!["kondo".to_string(), "natsume".to_string()];
    let plan = |set| Plan {
        l0: 1.5e-4,
        end: 0.01,
        start: Start::Hemisphere,
        set,
    };
    let got = static_angles(&models, &[60.0, 90.0], &plan(&[])).unwrap();
    assert_eq!(got.len(), 4);
    for (k, young) in [(0, 60.0), (1, 90.0)] {
        let t = got[k].expect("kondo holds a coarse cap");
        assert!((t - young).abs() <= 10.0, "kondo {young}: {t:.1}");
    }
    let set = ["wetting.contact_angle_deg=90".to_string()];
    let forced = static_angles(&models[..1], &[60.0, 90.0], &plan(&set)).unwrap();
    assert_eq!(forced[0], got[1]);
    // natsume's own row, not kondo's.
    assert!(
        got[2].is_some_and(|t| (t - 42.5).abs() < 1.0),
        "{:?}",
        got[2]
    );
}

/// `--start young`: each case starts from the lattice cap of its Young angle, holding as
/// many particles as the hemisphere within 2 % (687 at the coarse spacing, R = 6.7 l0;
/// measured 683–699), and θ/2 reads it 0–7° above its Young angle, as it reads the
/// hemisphere 94.2° (a lattice drop's outermost layer; measured +1.4° at 30° to +6.1° at
/// 120°).
#[test]
fn a_young_start_is_the_cap_of_the_cases_angle() {
    let l0 = 1.5e-4;
    let drop = |theta: f64, start| {
        let plan = Plan {
            l0,
            end: 0.01,
            start,
            set: &[],
        };
        let sc = case_scenario("natsume", theta, &plan)
            .expect("valid case")
            .1;
        let sim = crate::run::simulation(&sc).expect("geometry");
        let pos = &sim.particles.pos[..sim.particles.n_fluid()];
        let half = crate::measure::contact_angle_half_deg(pos, -l0, l0).expect("θ/2");
        (pos.len(), half)
    };
    let (n_hemi, half_hemi) = drop(40.0, Start::Hemisphere);
    assert_eq!(drop(140.0, Start::Hemisphere), (n_hemi, half_hemi));
    assert!(
        (half_hemi - 92.0).abs() < 3.0,
        "hemisphere at {half_hemi:.1}°"
    );
    for theta in [30.0, 40.0, 60.0, 90.0, 120.0, 140.0, 150.0] {
        let (n, half) = drop(theta, Start::Young);
        let dn = n as f64 / n_hemi as f64 - 1.0;
        assert!(dn.abs() < 0.02, "{theta}°: {n} particles vs {n_hemi}");
        let above = half - theta;
        assert!((0.0..7.0).contains(&above), "{theta}°: θ/2 {half:.1}°");
    }
}

/// Each model's cases run on its own core: `adhesion` on the consistent projection (as its
/// built-in scenarios), the others on the default one; a `--set` still overrides it.
#[test]
fn adhesion_cases_run_on_the_consistent_core() {
    use crate::pressure::settings::GradientForm;
    let form = |model: &str, set: &[String]| {
        let plan = Plan {
            l0: 1.5e-4,
            end: 0.01,
            start: Start::Hemisphere,
            set,
        };
        let sc = case_scenario(model, 60.0, &plan).unwrap().1;
        (
            sc.pressure.gradient_form,
            sc.pressure.clip_negative,
            sc.pressure.tolerance,
        )
    };
    let (g, clip, tol) = form("adhesion", &[]);
    assert_eq!((g, clip), (GradientForm::Consistent, false));
    assert!((tol - 1e-3).abs() < 1e-15, "{tol}");
    for m in ["kondo", "natsume"] {
        assert_ne!(form(m, &[]).0, GradientForm::Consistent, "{m}");
    }
    let back = vec!["pressure.gradient_form=\"difference\"".to_string()];
    assert_ne!(form("adhesion", &back).0, GradientForm::Consistent);
}
