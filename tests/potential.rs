//! Lattice constants of the Kondo potential and of the proposed coefficients (docs/method.md §11.2,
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

/// On a flat liquid layer the Kondo force pulls the surface particle into the liquid with
/// C_ll α0 and leaves particles three layers down free of force (docs/method.md §3).
#[test]
fn kondo_force_on_a_flat_surface() {
    use nureru::models::surface_tension::kondo2007::KondoForce;
    use nureru::operators::Cloud;
    use nureru::particles::{Kind, Vec3};
    let re = 3.1 * L0;
    let mut pos = Vec::new();
    for k in -7..=0i64 {
        for j in -5..=5i64 {
            for i in -5..=5i64 {
                pos.push(Vec3::new(i as f64, j as f64, k as f64) * L0);
            }
        }
    }
    let kind = vec![Kind::Fluid; pos.len()];
    let cloud = Cloud {
        pos: &pos,
        kind: &kind,
    };
    let nbrs = |i: usize| -> Vec<u32> {
        (0..pos.len() as u32)
            .filter(|&j| j as usize != i && (pos[j as usize] - pos[i]).norm() <= re)
            .collect()
    };
    let at = |k: i64| {
        pos.iter()
            .position(|p| *p == Vec3::new(0.0, 0.0, k as f64 * L0))
            .expect("site")
    };
    let model = KondoForce::new(0.0728, 90.0, L0, re);
    let c = PotentialConstants::compute(L0, re);
    let top = model.force(at(0), &nbrs(at(0)), &cloud);
    assert!(top.z < 0.0, "points into the liquid: {top:?}");
    assert!((top.norm() / (model.c_ll * c.alpha0) - 1.0).abs() < 1e-12);
    assert!(top.x.abs() < 1e-18 && top.y.abs() < 1e-18);
    let deep = model.force(at(-3), &nbrs(at(-3)), &cloud);
    assert!(deep.norm() < 1e-3 * top.norm(), "{deep:?}");
}

/// With a wetting model on, the capillary limit of docs/method.md §15 is checked (0.047 ms for
/// water at l0 = 0.1 mm) and an unknown model or eq. (37) direction, a Heaviside width of 0,
/// or a key the model does not read, is refused with its key.
#[test]
fn wetting_scenarios_check_the_capillary_limit() {
    use nureru::scenario::Scenario;
    let text = |model: &str, dt: f64| {
        format!(
            "name = \"w\"\n[numerics]\nl0 = 1.0e-4\ndt = {dt:e}\nsteps = 1\n[fluid]\nmaterial = \"water\"\n[wetting]\nmodel = \"{model}\"\ncontact_angle_deg = 90.0\n[[geometry]]\ntype = \"hemisphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0e-3\n"
        )
    };
    let err = Scenario::from_toml(&text("potts", 1e-5), "w").expect_err("unknown model");
    assert_eq!(err.key(), Some("wetting.model"));
    assert_eq!(err.line(), Some(9));
    // A scenario whose `contact_angle_deg` line (line 10) is replaced by `lines` is refused
    // with the key of the last of them, its line and a message that says what is accepted.
    let refused = |model: &str, lines: &str, key: &str, says: &str| {
        let bad = text(model, 1e-5).replace("contact_angle_deg = 90.0\n", &format!("{lines}\n"));
        let err = Scenario::from_toml(&bad, "w").expect_err(lines);
        assert_eq!(err.key(), Some(key), "{err}");
        assert_eq!(err.line(), Some(9 + lines.lines().count()));
        assert!(err.to_string().contains(says), "{err}");
    };
    let natsume = |line: &str| format!("young_angle_deg = 90.0\n{line}");
    // An unknown direction of eq. (37) on the targets.
    let sideways = natsume("eq37_direction = \"tangent\"");
    refused(
        "natsume",
        &sideways,
        "wetting.eq37_direction",
        "expected `force` or `normal`",
    );
    refused(
        "kondo",
        "eq37_direction = \"normal\"",
        "wetting.eq37_direction",
        "natsume",
    );
    // A Heaviside of no width.
    let width0 = natsume("heaviside_width = 0.0");
    refused("natsume", &width0, "wetting.heaviside_width", "> 0");
    // A setting the chosen model would ignore is refused, not dropped: a natsume key under
    // kondo, kondo's prescribed angle under natsume, a [wetting] table without a model.
    let width = "heaviside_width = 0.864";
    refused("kondo", width, "wetting.heaviside_width", "natsume");
    let angle = "contact_angle_deg = 60.0";
    refused(
        "natsume",
        angle,
        "wetting.contact_angle_deg",
        "`kondo` model",
    );
    let no_model = text("kondo", 1e-5).replace("model = \"kondo\"\n", "");
    let err = Scenario::from_toml(&no_model, "w").expect_err("no model");
    assert_eq!(err.key(), Some("wetting.contact_angle_deg"), "{err}");
    assert!(err.to_string().contains("no `model`"), "{err}");
    // With several keys, the one written first is named (not the alphabetical first).
    let two = no_model.replace(
        "contact_angle_deg = 90.0\n",
        "young_angle_deg = 90.0\ncontact_angle_deg = 90.0\n",
    );
    let err = Scenario::from_toml(&two, "w").expect_err("no model");
    assert_eq!(err.key(), Some("wetting.young_angle_deg"), "{err}");
    assert_eq!(err.line(), Some(9), "{err}");
    // An explicit `model = "none"` switches the whole table off, whatever it holds.
    Scenario::from_toml(&text("none", 1e-5), "w").expect("switched off");
    // Another model's key is refused even at its default value: each model's table holds
    // its own keys only.
    let at_default =
        text("kondo", 1e-5).replace("[[geometry]]", "r_wn = 3.1\nr_pin = 3.1\n[[geometry]]");
    let err = Scenario::from_toml(&at_default, "w").expect_err("natsume keys under kondo");
    assert_eq!(err.key(), Some("wetting.r_pin"), "{err}");
    assert_eq!(err.line(), Some(12), "{err}");
    // What a run writes back (`scenario.toml`) is the model's own table, and reads back.
    let sc = Scenario::from_toml(&text("kondo", 1e-5), "w").expect("valid");
    let written = toml::to_string(&sc.wetting).expect("serialises");
    assert!(
        written.contains("contact_angle_deg") && !written.contains("r_pin"),
        "{written}"
    );
    let back: nureru::scenario::WettingSpec = toml::from_str(&written).expect("reads back");
    assert_eq!(back, sc.wetting);
    let lim = nureru::stability::limits(&sc, 1e-3);
    let cap = lim
        .iter()
        .find(|l| l.name == "capillary")
        .expect("capillary limit");
    assert!((cap.dt_max_s - 4.68e-5).abs() < 0.01e-5, "{}", cap.dt_max_s);
    let sc = Scenario::from_toml(&text("kondo", 6e-5), "w").expect("valid");
    let msg = nureru::run::prepare(sc, false)
        .err()
        .expect("refused")
        .to_string();
    assert!(msg.contains("capillary"), "{msg}");
}
