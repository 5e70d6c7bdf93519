//! Materials library and Kitazaki–Hata wetting quantities (eqs. 5, 28, 33, 40; docs/method.md §12).

use nureru::models::kitazaki_hata1972::{
    Kind, SurfaceEnergy, Wetting, find, gamma_sl, library, spreading_work,
    synthetic_dispersive_solid, wetting, work_of_adhesion, young_cos,
};

fn energy(name: &str) -> SurfaceEnergy {
    find(name)
        .unwrap_or_else(|| panic!("{name} missing"))
        .energy
}

fn water() -> SurfaceEnergy {
    energy("water")
}

fn theta(solid: &SurfaceEnergy) -> f64 {
    match wetting(solid, &water()) {
        Wetting::Partial(t) => t,
        w => panic!("expected partial wetting, got {w:?}"),
    }
}

#[test]
fn library_contents() {
    let lib = library();
    for name in ["water", "glass", "nylon", "adjusted-paraffin", "lotus-leaf"] {
        let m = lib.iter().find(|m| m.name == name).expect(name);
        assert!(!m.source.is_empty());
    }
    let w = find("water").unwrap();
    assert_eq!(w.kind, Kind::Liquid);
    assert!((w.energy.total() - 72.8).abs() < 1e-12);
    assert_eq!(w.density, Some(1000.0));
    assert_eq!(w.viscosity, Some(1.0e-3));
    assert!((energy("glass").total() - 76.0).abs() < 1e-12);
    assert!((energy("nylon").total() - 46.5).abs() < 1e-12);
    assert!(find("nylon").unwrap().note.unwrap().contains("24.4"));
    let leaf = find("lotus-leaf").unwrap();
    assert_eq!(leaf.energy, energy("adjusted-paraffin"));
    assert_eq!(leaf.density, Some(500.0));
    assert_eq!(leaf.youngs_modulus, Some(1.0e6));
    assert_eq!(leaf.poisson_ratio, Some(0.1));
    assert_eq!(find("Adjusted_Paraffin").unwrap().name, "adjusted-paraffin");
}

/// The two probe liquids: Kitazaki–Hata totals 50.8 and 47.7 mN/m, and Young angles from
/// eq. (40) on the paper's solids: diiodomethane (nearly dispersive) wets glass at 45.0°,
/// nylon at 33.0° and stands at 110.6° on the dispersive paraffin; ethylene glycol spreads on
/// glass (cos θ = 1.11), wets nylon at 36.8° and stands at 116.5° on paraffin.
#[test]
fn probe_liquids_have_their_components_and_young_angles() {
    let angle = |solid: &str, liquid: &str| match wetting(&energy(solid), &energy(liquid)) {
        Wetting::Partial(t) => t,
        w => panic!("{liquid} on {solid}: {w:?}"),
    };
    for (liquid, total, rho) in [
        ("diiodomethane", 50.8, 3325.0),
        ("ethylene-glycol", 47.7, 1110.0),
    ] {
        let m = find(liquid).expect(liquid);
        assert_eq!(m.kind, Kind::Liquid);
        assert!((m.energy.total() - total).abs() < 1e-9, "{liquid}");
        assert_eq!(m.density, Some(rho));
        assert!(m.source.contains("Kitazaki"));
    }
    for (solid, liquid, expected) in [
        ("glass", "diiodomethane", 44.97),
        ("nylon", "diiodomethane", 33.00),
        ("adjusted-paraffin", "diiodomethane", 110.57),
        ("nylon", "ethylene-glycol", 36.82),
        ("adjusted-paraffin", "ethylene-glycol", 116.49),
    ] {
        let t = angle(solid, liquid);
        assert!((t - expected).abs() < 0.01, "{liquid} on {solid}: {t:.3}°");
    }
    let glycol_on_glass = wetting(&energy("glass"), &energy("ethylene-glycol"));
    assert_eq!(glycol_on_glass, Wetting::Complete);
}

#[test]
fn gamma_sl_table_2() {
    let g = gamma_sl(&energy("glass"), &water());
    assert!((g - 13.1).abs() <= 0.1, "glass {g}");
    let p = gamma_sl(&energy("adjusted-paraffin"), &water());
    assert!((p - 52.6).abs() <= 0.1, "paraffin {p}");
    let l = gamma_sl(&energy("lotus-leaf"), &water());
    assert!((l - 52.6).abs() <= 0.1, "leaf {l}");
}

#[test]
fn young_angles_section_12_1() {
    for (name, expected) in [
        ("glass", 30.2),
        ("nylon", 71.8),
        ("adjusted-paraffin", 130.0),
        ("lotus-leaf", 130.0),
    ] {
        let t = theta(&energy(name));
        assert!((t - expected).abs() <= 0.2, "{name}: {t} vs {expected}");
    }
}

#[test]
fn synthetic_solids_section_12_6() {
    let wl = water();
    for k in 0..=12 {
        let th = 30.0 + 10.0 * k as f64;
        let s = synthetic_dispersive_solid(th, &wl);
        assert_eq!(s.dipole, 0.0);
        assert_eq!(s.hydrogen, 0.0);
        let t = theta(&s);
        assert!((t - th).abs() < 1e-9, "{th}: {t}");
    }
    let s = synthetic_dispersive_solid(130.0, &wl);
    assert!((s.total() - 5.81).abs() <= 0.01, "{}", s.total());
    let g = gamma_sl(&s, &wl);
    assert!((g - 52.60).abs() <= 0.01, "{g}");
}

#[test]
fn complete_and_non_wetting() {
    let wl = water();
    let huge = SurfaceEnergy::new(1.0e4, 1.0e4, 1.0e4);
    assert!(young_cos(&huge, &wl) > 1.0);
    assert_eq!(wetting(&huge, &wl), Wetting::Complete);
    // A solid with no surface energy is the most liquid-repelling one eq. (40) allows:
    // γ_sl = γ_l, cos θ = −1 exactly (W_a = 0). With non-negative components eq. (40) gives
    // cos θ ≥ −1, so `NonWetting` is reached only from a cos θ below −1 (checked on from_cos).
    let repelling = SurfaceEnergy::new(0.0, 0.0, 0.0);
    let c = young_cos(&repelling, &wl);
    assert!((c + 1.0).abs() < 1e-12);
    let t = wetting(&repelling, &wl).theta_deg().unwrap();
    assert!((t - 180.0).abs() < 1e-6);
    assert_eq!(Wetting::from_cos(-1.5), Wetting::NonWetting);
    assert_eq!(Wetting::from_cos(-1.0 - 1e-9), Wetting::NonWetting);
    assert_eq!(Wetting::from_cos(1.0 + 1e-9), Wetting::Complete);
    assert_eq!(Wetting::from_cos(f64::NAN), Wetting::NonWetting);
    for c in [-1.0, -0.3, 0.0, 0.7, 1.0] {
        let t = Wetting::from_cos(c).theta_deg().unwrap();
        assert!(t.is_finite() && (0.0..=180.0).contains(&t));
    }
    let none = SurfaceEnergy::new(0.0, 0.0, 0.0);
    assert_eq!(wetting(&energy("glass"), &none), Wetting::Complete);
}

#[test]
fn young_dupre_identities() {
    let wl = water();
    let gl = wl.total();
    let mut solids: Vec<SurfaceEnergy> = library()
        .into_iter()
        .filter(|m| m.kind == Kind::Solid)
        .map(|m| m.energy)
        .collect();
    solids.extend((0..=12).map(|k| synthetic_dispersive_solid(30.0 + 10.0 * k as f64, &wl)));
    solids.push(SurfaceEnergy::new(1.0e3, 5.0, 0.0));
    for s in &solids {
        let c = young_cos(s, &wl);
        let wa = work_of_adhesion(s, &wl);
        let ws = spreading_work(s, &wl);
        assert!((wa - gl * (1.0 + c)).abs() < 1e-12, "W_a {s:?}");
        assert!((ws - gl * (c - 1.0)).abs() < 1e-12, "W_s {s:?}");
    }
    // docs/method.md §12 derived works.
    let g = energy("glass");
    assert!((work_of_adhesion(&g, &wl) - 135.725).abs() < 1e-3);
    assert!((spreading_work(&energy("nylon"), &wl) - -50.1).abs() < 0.05);
}

#[test]
fn cli_materials_json() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args(["materials", "--json"])
        .output()
        .expect("run nureru");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(v["liquid"]["name"], "water");
    let solids = v["solids"].as_array().expect("solids array");
    let glass = solids
        .iter()
        .find(|s| s["name"] == "glass")
        .expect("glass listed");
    let t = glass["theta_deg"].as_f64().unwrap();
    assert!((t - 30.2).abs() <= 0.2);
    assert!((glass["gamma_sl"].as_f64().unwrap() - 13.1).abs() <= 0.1);

    let text = std::process::Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args(["materials"])
        .output()
        .expect("run nureru");
    assert!(text.status.success());
    let s = String::from_utf8_lossy(&text.stdout);
    assert!(s.contains("glass") && s.contains("lotus-leaf") && s.contains("Table 3"));

    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_nureru"))
        .args(["materials", "--liquid", "glass"])
        .output()
        .expect("run nureru");
    assert_eq!(bad.status.code(), Some(2));
}
