//! Dam break (n² = 2 column, thin 3-D slab) against Martin & Moyce (1952).
//!
//! Z = (front − back wall) / a, T = t sqrt(2 g / a); compared for 1 ≤ T ≤ 3 within ±10 %.
//!
//! Time origin: the experiment's t = 0 (gate release) is uncertain and the measured front
//! starts late; the simulated release is instantaneous. The simulation's time axis is
//! shifted by δ, the mean lag at the Martin–Moyce points with T < 1 (outside the checked
//! window): δ = mean(T_sim(Z_ref) − T_ref). No other fitting.

use nureru::measure::surge_front;
use nureru::scenario::builtin;

/// (T, Z) of the n² = 2 Martin–Moyce series shipped in shared/validation.
fn martin_moyce() -> Vec<(f64, f64)> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/validation/dam-break/martin_moyce_1952.csv"
    );
    let text = std::fs::read_to_string(path).expect("validation data");
    let mut v: Vec<(f64, f64)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            if f.get(1) != Some(&"2") {
                return None;
            }
            Some((f.get(3)?.parse().ok()?, f.get(4)?.parse().ok()?))
        })
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// Simulated T at which the front first reaches Z (linear interpolation).
fn time_at(series: &[(f64, f64)], z: f64) -> f64 {
    let k = series
        .iter()
        .position(|p| p.1 >= z)
        .expect("front reaches Z");
    if k == 0 {
        return series[0].0;
    }
    let (a, b) = (series[k - 1], series[k]);
    a.0 + (b.0 - a.0) * (z - a.1) / (b.1 - a.1).max(1e-12)
}

#[test]
fn surge_front_matches_martin_moyce() {
    let sc = builtin::load("dam-break", &[]).expect("scenario");
    let l0 = sc.numerics.l0;
    let a = 20.0 * l0;
    let g = 9.81;
    let t_scale = (2.0 * g / a).sqrt();
    let back_wall = -0.5 * l0;
    let mut sim = nureru::run::simulation(&sc).expect("geometry");
    let mut series = Vec::new();
    while sim.time * t_scale < 3.3 {
        sim.step().expect("stable dam break");
        series.push((sim.time * t_scale, (surge_front(&sim) - back_wall) / a));
    }
    let data = martin_moyce();
    let early: Vec<f64> = data
        .iter()
        .filter(|(t, _)| *t < 1.0)
        .map(|(t, z)| time_at(&series, *z) - t)
        .collect();
    let delta = early.iter().sum::<f64>() / early.len() as f64;
    println!(
        "time-origin shift δ = {delta:+.3} (from {} points with T < 1)",
        early.len()
    );
    let mut checked = 0;
    for (t, z_ref) in data.iter().filter(|(t, _)| (1.0..=3.0).contains(t)) {
        let z = series
            .iter()
            .min_by(|p, q| (p.0 - delta - t).abs().total_cmp(&(q.0 - delta - t).abs()))
            .map(|p| p.1)
            .expect("series");
        println!(
            "T = {t:.3}: Z = {z:.3} vs {z_ref:.3} ({:+.1} %)",
            (z / z_ref - 1.0) * 100.0
        );
        assert!(
            (z / z_ref - 1.0).abs() <= 0.10,
            "T = {t}: Z = {z}, measured {z_ref}"
        );
        checked += 1;
    }
    assert!(checked >= 4);
}
