//! The `natsume` wetting model's pieces on perfect lattices (METHOD §7, §12.4, §12.7).

use nureru::models::surface_tension::classify::Classifier;
use nureru::models::surface_tension::natsume2022::{calibration_factor, heaviside};

fn classifier(l0: f64) -> Classifier {
    Classifier {
        l0,
        re_st: 3.1 * l0,
        alpha0: f64::NAN,
        eta: 0.2,
        beta1: 0.2,
        beta2: 0.8,
        marrone_h: 1.05 * l0,
        r_wn: 3.1 * l0,
        r_pin: 1.5 * l0,
    }
}

#[test]
fn calibration_factor_of_the_reference_sphere() {
    let k = calibration_factor(&classifier(1e-4), false);
    let k2 = calibration_factor(&classifier(2e-4), false);
    println!("k_cal = {k:.6} {k2:.6}");
    assert!((k - k2).abs() < 1e-9, "k_cal must be a lattice number");
    let ks = calibration_factor(&classifier(1e-4), true);
    println!("smoothed k_cal = {ks:.6}");
}

#[test]
fn heaviside_table() {
    for (x, h) in [
        (0.0, 1.0),
        (0.1, 0.985),
        (0.1875, 0.909),
        (0.25, 0.804),
        (0.375, 0.5),
        (0.5, 0.196),
        (0.5625, 0.091),
        (0.65, 0.015),
        (0.75, 0.0),
        (0.9, 0.0),
    ] {
        assert!(
            (heaviside(x, 0.75) - h).abs() < 1.5e-3,
            "H({x}) = {} vs {h}",
            heaviside(x, 0.75)
        );
    }
}
