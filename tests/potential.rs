//! Lattice constants of the Kondo potential and of the proposed coefficients (METHOD §5.2,
//! §7.1.1, §7.7, §12.2).

use nureru::models::surface_tension::kondo2007::{PotentialConstants, g, phi};

const L0: f64 = 1e-4;

#[test]
fn potential_is_the_antiderivative_of_the_force() {
    let re = 3.1 * L0;
    for k in 1..60 {
        let r = k as f64 * re / 60.0;
        let h = 1e-9 * L0;
        let dphi = (phi(r + h, L0, re) - phi(r - h, L0, re)) / (2.0 * h);
        assert!((dphi + g(r, L0, re)).abs() < 1e-6 * L0 * L0, "r = {r}");
    }
    assert_eq!(phi(re, L0, re), 0.0);
    assert!((phi(L0, L0, re) - (re - L0).powi(3) / 6.0).abs() < 1e-24);
}

#[test]
fn lattice_constants_match_method_12_2() {
    let re = 3.1 * L0;
    let c = PotentialConstants::compute(L0, re);
    let l2 = L0 * L0;
    assert!(
        (c.alpha0 / l2 - 20.2154).abs() < 1e-4,
        "alpha0 = {}",
        c.alpha0 / l2
    );
    assert!((c.t_n - 20.2154).abs() < 1e-4, "T_n = {}", c.t_n);
    assert!((c.t_e - 13.0353).abs() < 1e-4, "T_e = {}", c.t_e);
    assert!((c.t_n - c.t_e - 7.1801).abs() < 1e-4);
    assert!(
        (c.kondo_phi_sum / (l2 * L0) - 26.4577).abs() < 1e-4,
        "sum = {}",
        c.kondo_phi_sum / (l2 * L0)
    );
    // Depth profile of |F^l| / alpha0: 1.000, 0.528, 0.0099, ~0.
    let d: Vec<f64> = (0..4).map(|k| c.depth_ratio(k, L0, re)).collect();
    assert!((d[0] - 1.0).abs() < 1e-9);
    assert!((d[1] - 0.528).abs() < 1e-3, "{d:?}");
    assert!((d[2] - 0.0099).abs() < 1e-4, "{d:?}");
    assert!(d[3] < 1e-3, "{d:?}");
}

#[test]
fn water_coefficients_match_method_12_2() {
    let re = 3.1 * L0;
    let c = PotentialConstants::compute(L0, re);
    let gamma = 0.0728;
    let c_ll = c.kondo_c_ll(gamma, L0);
    assert!((c_ll - 55.0).abs() < 0.05, "Kondo C_ll = {c_ll}");
    assert!((c.proposed_c(gamma, L0) - 101.4).abs() < 0.05);
    // |F^l|^flat: proposed 2.05e-5 N, Kondo 1.11e-5 N.
    assert!((c.proposed_c(gamma, L0) * c.alpha0 - 2.05e-5).abs() < 0.01e-5);
    assert!((c_ll * c.alpha0 - 1.11e-5).abs() < 0.01e-5);
    // Eq. (6): theta = 90 deg halves C_ll; the 12.6 table's 130 deg row gives 0.179.
    assert!((PotentialConstants::kondo_c_sl(1.0, 90.0) - 0.5).abs() < 1e-12);
    assert!((PotentialConstants::kondo_c_sl(1.0, 130.0) - 0.179).abs() < 1e-3);
}
