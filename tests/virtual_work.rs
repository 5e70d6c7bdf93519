//! Static virtual-work test of the wetting models on lattice caps
//! (`models::surface_tension::virtual_work`): which contact angle do their forces hold a drop
//! at, before any dynamics? Against Young's equation, Q / (2π a² γ_l) = cos θ_Y − cos θ.

use nureru::models::surface_tension::natsume2022::{Eq37Direction, NatsumeParams};
use nureru::models::surface_tension::virtual_work::{
    CapOnPlate, REFERENCE_RADIUS, cap_angles, preferred_angle,
};
use nureru::particles::Vec3;

/// Caps of 20°, 30°, …, 160° on a plate, with the default detection parameters.
fn caps() -> Vec<(f64, CapOnPlate)> {
    let spec = NatsumeParams::default().cap_reading();
    cap_angles()
        .into_iter()
        .map(|t| (t, CapOnPlate::new(t, REFERENCE_RADIUS, &spec)))
        .collect()
}

/// (θ, Q) over `caps` for the forces `force(cap)`.
fn curve(caps: &[(f64, CapOnPlate)], force: impl Fn(&CapOnPlate) -> Vec<Vec3>) -> Vec<(f64, f64)> {
    caps.iter()
        .map(|(t, c)| (*t, c.spreading_work(&force(c))))
        .collect()
}

/// Sensitivity dQ/d(cos θ_Y) of a cap's virtual work between θ_Y = 30° and 150°: 1 for
/// Young's equation.
fn young_sensitivity(q30: f64, q150: f64) -> f64 {
    (q30 - q150) / (30f64.to_radians().cos() - 150f64.to_radians().cos())
}

#[test]
fn the_kondo_potential_holds_drops_near_the_prescribed_angle() {
    // Kondo's pair forces on every liquid particle represent the Young energy: the solids of
    // 60°, 90°, 120° and 150° hold the lattice cap at 54.6°, 86.7°, 119.3° and 143.3°
    // (measured), and the virtual work moves with cos θ_Y at 0.88 (60° cap) and 0.90 (90°
    // cap) of the continuum rate. (On the 30° solid Q > 0 down to 20°: it spreads further.)
    let caps = caps();
    for young in [60.0, 90.0, 120.0, 150.0] {
        let q = curve(&caps, |c| c.kondo_forces(young));
        let found = preferred_angle(&q).expect("a stable angle");
        assert!((found - young).abs() <= 8.0, "θ_Y {young}: {found:.1}°");
    }
    for (_, cap) in [&caps[4], &caps[7]] {
        let b = young_sensitivity(
            cap.spreading_work(&cap.kondo_forces(30.0)),
            cap.spreading_work(&cap.kondo_forces(150.0)),
        );
        assert!((b - 1.0).abs() <= 0.2, "dQ/dcos θ_Y = {b:.3}");
    }
}

#[test]
fn natsume_forces_pull_harder_on_a_more_wettable_solid() {
    // The direction Young's equation asks for: the virtual work grows with cos θ_Y (a more
    // wettable solid pulls the drop flatter). Its rate is 1 in the continuum; under A9 the
    // solid enters only as K γ_l cos θ_Y S_w, normal to a flat wall, on the wetting targets
    // near the contact line, and the rate is 0.363 (60° cap) and 0.184 (90° cap), measured:
    // docs/natsume.md records the angles it holds.
    let spec = NatsumeParams::default().cap_reading();
    for theta in [60.0, 90.0] {
        let cap = CapOnPlate::new(theta, REFERENCE_RADIUS, &spec);
        let b = young_sensitivity(
            cap.spreading_work(&cap.natsume_forces(&spec, 30.0)),
            cap.spreading_work(&cap.natsume_forces(&spec, 150.0)),
        );
        assert!(b > 0.1, "cap {theta}°: dQ/dcos θ_Y = {b:.3}");
    }
}

#[test]
fn eq37_along_the_normal_orders_the_solids_like_young() {
    // `eq37_direction = "normal"` (eq. 37's first line: along n^in with the normal part
    // F_i · n^in) lets the solid reach the tangential force on the contact line through the
    // tilt of n^in, so the preferred angle rises with θ_Y over the whole range (measured
    // 37.2°, 44.5°, 78.7°, 98.8°, 108.4° for 30–150°; the default direction along F_i gives
    // 38.4–69.9°) and the virtual work moves with cos θ_Y at 0.82 (60° cap) and 0.54 (90° cap)
    // of Young's rate (0.36 and 0.18 along F_i). Still short of Young at both ends.
    let caps = caps();
    let spec = NatsumeParams {
        eq37_direction: Eq37Direction::Normal,
        ..NatsumeParams::default()
    }
    .cap_reading();
    let found: Vec<f64> = [30.0, 60.0, 90.0, 120.0, 150.0]
        .iter()
        .map(|&y| {
            let q = curve(&caps, |c| c.natsume_forces(&spec, y));
            preferred_angle(&q).expect("a stable angle")
        })
        .collect();
    assert!(found.windows(2).all(|w| w[1] > w[0] + 5.0), "{found:?}");
    assert!(found[4] > 100.0, "150° solid: {:.1}°", found[4]);
    for (_, cap) in [&caps[4], &caps[7]] {
        let b = young_sensitivity(
            cap.spreading_work(&cap.natsume_forces(&spec, 30.0)),
            cap.spreading_work(&cap.natsume_forces(&spec, 150.0)),
        );
        assert!((0.5..=1.2).contains(&b), "dQ/dcos θ_Y = {b:.3}");
    }
}
