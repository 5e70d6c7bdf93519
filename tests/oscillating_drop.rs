//! The free drop's l = 2 oscillation against Rayleigh (1879): the dynamic check of the
//! calibrated surface tension (`nureru oscillate`, `src/oscillation.rs`).

use nureru::oscillation::{Oscillation, oscillate, spheroid_scenario};

fn released(radius_l0: f64, steps: u64) -> Oscillation {
    let sc = spheroid_scenario(radius_l0, 1.2, steps, &[]).expect("scenario");
    oscillate(sc, false).expect("the drop stays stable")
}

fn period_error(o: &Oscillation) -> f64 {
    let p = o.period().expect("at least three turning points");
    p / o.rayleigh_period - 1.0
}

/// A water drop of R = 10 l0 (1 mm) released as a c/a = 1.2 spheroid oscillates with
/// Rayleigh's l = 2 period 2π √(ρR³/8γ) = 8.23 ms within ±10 % (measured −7.5 % on
/// 2026-12-18: the calibrated force is 1.17 γ_l stiff for this mode), and the coarser
/// R = 6 l0 drop is stiffer still (−29.5 %). The effective surface tension falls with R/l0
/// (R = 8, 13, 16 l0: −14 %, −2.9 %, +7.7 %; docs/wetting.md), so this
/// pins the resolution trend, not a convergence.
#[test]
fn a_released_spheroid_oscillates_at_the_rayleigh_period() {
    let fine = released(10.0, 2000);
    let e_fine = period_error(&fine);
    assert!(
        e_fine.abs() <= 0.10,
        "R = 10 l0: period {:.3} ms against Rayleigh's {:.3} ms ({:+.1} %)",
        1e3 * fine.period().unwrap(),
        1e3 * fine.rayleigh_period,
        100.0 * e_fine
    );
    let coarse = released(6.0, 1000);
    let e_coarse = period_error(&coarse);
    assert!(
        e_coarse.abs() > e_fine.abs(),
        "the coarser drop is not stiffer: R = 6 l0 {:+.1} %, R = 10 l0 {:+.1} %",
        100.0 * e_coarse,
        100.0 * e_fine
    );
}

/// A time step above the capillary limit is refused before the first step, naming the limit
/// (the checks of `nureru run`), instead of a drop that blows up at step 1.
#[test]
fn an_unstable_time_step_is_refused_with_its_limit() {
    let sc = spheroid_scenario(10.0, 1.2, 10, &["numerics.dt=2e-4".to_string()]).unwrap();
    let e = oscillate(sc, false).expect_err("dt = 0.2 ms is above the capillary limit");
    let msg = e.to_string();
    assert!(
        msg.contains("capillary limit 4.676e-5"),
        "names the limit: {msg}"
    );
}
