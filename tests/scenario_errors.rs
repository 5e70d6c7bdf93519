//! Scenario errors name the dotted key and the 1-based line: unknown keys, wrong types,
//! impossible values, and a dt above a stability limit. Every built-in scenario parses.
//! Geometry errors found after parsing are in `geometry_errors.rs`.

mod common;

use common::{BASE, assert_names, geometry_blocks, line_of, parse_err};
use nureru::run::{self, RunError};
use nureru::scenario::{Scenario, ScenarioError, builtin};

#[test]
fn base_scenario_is_valid_and_builds() {
    let sc = Scenario::from_toml(BASE, "errors.toml").expect("valid");
    let sim = nureru::run::simulation(&sc).expect("geometry");
    assert_eq!(sim.particles.n_fluid(), 216);
    assert_eq!(sim.particles.len(), 216 + 400);
}

#[test]
fn unknown_key_names_key_and_line() {
    let text = BASE.replace("steps = 1\n", "steps = 1\nre_fator = 2.1\n");
    let line = line_of(&text, "re_fator", 1);
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Parse { .. }), "{e:?}");
    let msg = e.to_string();
    assert!(msg.contains("re_fator"), "{msg}");
    assert_eq!(e.line(), Some(line), "{msg}");
    assert_eq!(e.key(), Some("numerics.re_fator"), "{msg}");
    // The parser lists the valid keys, so the intended `re_grad` is visible.
    assert!(msg.contains("re_grad"), "{msg}");
}

#[test]
fn unknown_geometry_type_names_its_line() {
    let text = BASE.replace("type = \"plate\"", "type = \"plat\"");
    let e = parse_err(&text);
    let msg = e.to_string();
    assert!(msg.contains("plat") && msg.contains("plate"), "{msg}");
    assert_eq!(
        e.line(),
        Some(line_of(&text, "type = \"plat\"", 1)),
        "{msg}"
    );
    assert!(e.key().unwrap_or("").starts_with("geometry"), "{msg}");
}

// Errors inside a [[geometry]] block: the parser only knows the span of the whole array
// (`Geometry` is an internally tagged enum), so `error::from_toml` deserializes each element
// on its own to name `geometry[i]`, the offending field and its line. A missing key is
// reported in the table whose header the parser points at.

#[test]
fn unknown_key_in_a_geometry_block_names_its_line() {
    let text = BASE.replace("count = [10, 10]\n", "count = [10, 10]\nwal_layers = 2\n");
    let line = line_of(&text, "wal_layers", 1);
    let e = parse_err(&text);
    let msg = e.to_string();
    assert!(msg.contains("wal_layers"), "{msg}");
    let key = e.key().unwrap_or("");
    assert!(key.starts_with("geometry"), "key {key:?}: {msg}");
    assert_eq!(e.line(), Some(line), "{msg}");
}

#[test]
fn wrong_type_in_a_geometry_block_names_its_block() {
    let text = BASE.replace("count = [10, 10]", "count = \"abc\"");
    let e = parse_err(&text);
    let msg = e.to_string();
    let key = e.key().unwrap_or("");
    assert!(key.starts_with("geometry"), "key {key:?}: {msg}");
    let line = e.line().expect("a line");
    let blocks = geometry_blocks(&text);
    assert!(
        blocks[1].contains(&line),
        "line {line} not in {:?}: {msg}",
        blocks[1]
    );
}

#[test]
fn missing_key_names_its_table() {
    let text = BASE.replace("material = \"water\"\n", "");
    let e = parse_err(&text);
    let msg = e.to_string();
    assert!(msg.contains("material"), "{msg}");
    assert_eq!(e.line(), Some(line_of(&text, "[fluid]", 1)), "{msg}");
    let key = e.key().unwrap_or("");
    assert!(
        key == "fluid" || key == "fluid.material",
        "key {key:?}: {msg}"
    );

    let text = BASE.replace("l0 = 1.0e-4\n", "");
    let e = parse_err(&text);
    let msg = e.to_string();
    assert!(msg.contains("l0"), "{msg}");
    let key = e.key().unwrap_or("");
    assert!(key.starts_with("numerics"), "key {key:?}: {msg}");
}

/// A missing top-level table is reported as such, not as an error "in" the key of line 1
/// (a file holding only `name` used to read "in `name`: missing field `numerics`").
#[test]
fn a_missing_top_level_table_is_named_as_top_level() {
    let e = parse_err("name = \"x\"\n");
    let msg = e.to_string();
    assert!(
        msg.contains("missing field `numerics` at the top level"),
        "{msg}"
    );
    assert!(!msg.contains("in `name`"), "{msg}");
    assert_eq!(e.key(), None, "{msg}");
}

#[test]
fn geometry_block_errors_name_index_field_and_line() {
    // Unknown field: the key and the line of the misspelt field in the second block.
    let text = BASE.replace("count = [10, 10]\n", "count = [10, 10]\nwal_layers = 2\n");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Parse { .. }), "{e:?}");
    assert_names(
        &e,
        "geometry[1].wal_layers",
        line_of(&text, "wal_layers", 1),
    );
    assert!(
        e.to_string().contains("wall_layers"),
        "lists the valid keys: {e}"
    );

    // Wrong type: the field is found although the parser's message does not name it.
    let text = BASE.replace("count = [10, 10]", "count = \"abc\"");
    let e = parse_err(&text);
    assert_names(&e, "geometry[1].count", line_of(&text, "count =", 1));
    assert!(
        e.to_string().contains("abc"),
        "keeps the parser's message: {e}"
    );

    // Wrong type in the first block.
    let text = BASE.replace("max = [5.0e-4, 5.0e-4, 5.0e-4]", "max = 5.0e-4");
    let e = parse_err(&text);
    assert_names(&e, "geometry[0].max", line_of(&text, "max =", 1));

    // Unknown shape type: the `type` key itself.
    let text = BASE.replace("type = \"plate\"", "type = \"plat\"");
    let e = parse_err(&text);
    assert_names(&e, "geometry[1].type", line_of(&text, "type = \"plat\"", 1));

    // Wrong type inside a nested inline table.
    let text = BASE.replace(
        "count = [10, 10]\n",
        "count = [10, 10]\nrotate = { axis = [0.0, 0.0, 1.0], angle_deg = \"ten\" }\n",
    );
    let e = parse_err(&text);
    assert_names(
        &e,
        "geometry[1].rotate.angle_deg",
        line_of(&text, "rotate =", 1),
    );

    // Missing field: reported in its block, at the block's header.
    let text = BASE.replace("count = [10, 10]\n", "");
    let e = parse_err(&text);
    let msg = e.to_string();
    assert!(msg.contains("missing field `count`"), "{msg}");
    assert!(msg.contains("in `geometry[1]`"), "{msg}");
    assert_names(&e, "geometry[1]", geometry_blocks(&text)[1].start);

    // Missing field inside a nested table: reported in that table.
    let text = BASE.replace(
        "count = [10, 10]\n",
        "count = [10, 10]\nrotate = { angle_deg = 10.0 }\n",
    );
    let e = parse_err(&text);
    let msg = e.to_string();
    assert!(msg.contains("missing field `axis`"), "{msg}");
    assert_names(&e, "geometry[1].rotate", line_of(&text, "rotate =", 1));
}

#[test]
fn geometry_block_errors_follow_blocks_separated_by_other_tables() {
    // A table between the two [[geometry]] blocks; the error is in the second block.
    let text = BASE
        .replace(
            "\n[[geometry]]\ntype = \"plate\"",
            "\n[output]\nseries_every = 5\n\n[[geometry]]\ntype = \"plate\"",
        )
        .replace("count = [10, 10]", "count = [10, 10, 10]");
    let e = parse_err(&text);
    assert_names(&e, "geometry[1].count", line_of(&text, "count =", 1));
}

#[test]
fn wrong_type_names_key_and_line() {
    let text = BASE.replace("l0 = 1.0e-4", "l0 = \"abc\"");
    let line = line_of(&text, "l0 =", 1);
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Parse { .. }), "{e:?}");
    assert_names(&e, "numerics.l0", line);
}

#[test]
fn negative_l0_names_key_and_line() {
    let text = BASE.replace("l0 = 1.0e-4", "l0 = -1.0");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_names(&e, "numerics.l0", line_of(&text, "l0 =", 1));
    assert!(e.to_string().contains("-1"), "{e}");
}

#[test]
fn negative_neighbour_skin_names_key_and_line() {
    let text = BASE.replace("steps = 1", "steps = 1\nneighbour_skin = -0.5");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_names(
        &e,
        "numerics.neighbour_skin",
        line_of(&text, "neighbour_skin =", 1),
    );
    assert!(e.to_string().contains("-0.5"), "{e}");
}

#[test]
fn impossible_wall_collision_distance_names_key_and_line() {
    let text = format!("{BASE}\n[pressure]\nwall_collision_distance = 2.0\n");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_names(
        &e,
        "pressure.wall_collision_distance",
        line_of(&text, "wall_collision_distance =", 1),
    );
    assert!(e.to_string().contains("1.5"), "{e}");
}

#[test]
fn out_of_range_zlib_level_names_key_and_line() {
    let text = format!("{BASE}\n[output]\nzlib_level = 12\n");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_names(&e, "output.zlib_level", line_of(&text, "zlib_level =", 1));
    assert!(e.to_string().contains("12"), "{e}");
    // A negative level is a type error (the level is unsigned), at the same key and line.
    let text = format!("{BASE}\n[output]\nzlib_level = -1\n");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Parse { .. }), "{e:?}");
    assert_names(&e, "output.zlib_level", line_of(&text, "zlib_level =", 1));
}

#[test]
fn gradient_form_names_key_and_line() {
    // The sum form without its projection is no longer a pressure step (docs/natsume.md):
    // refused with the key, its line and the forms there are.
    for form in ["sum", "average"] {
        let text = format!("{BASE}\n[pressure]\ngradient_form = \"{form}\"\n");
        let e = parse_err(&text);
        assert_names(
            &e,
            "pressure.gradient_form",
            line_of(&text, "gradient_form =", 1),
        );
        assert!(
            e.to_string().contains("`difference` or `consistent`"),
            "{e}"
        );
    }
    let ok = format!("{BASE}\n[pressure]\ngradient_form = \"consistent\"\n");
    assert!(Scenario::from_toml(&ok, "ok.toml").is_ok());
}

#[test]
fn zero_dt_names_key_and_line() {
    let text = BASE.replace("dt = 1.0e-5", "dt = 0.0");
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_names(&e, "numerics.dt", line_of(&text, "dt =", 1));
}

#[test]
fn negative_density_names_key_and_line() {
    let text = format!(
        "{BASE}\n[materials.water]\nsource = \"test\"\ndensity = -1000.0\nviscosity = 1.0e-3\n"
    );
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_names(
        &e,
        "materials.water.density",
        line_of(&text, "density =", 1),
    );
}

#[test]
fn non_positive_ellipsoid_axis_names_key_and_line() {
    let text = BASE.replace(
        "type = \"box\"\nmin = [0.0, 0.0, 0.0]\nmax = [5.0e-4, 5.0e-4, 5.0e-4]\n",
        "type = \"ellipsoid\"\ncenter = [2.0e-4, 2.0e-4, 3.0e-4]\nsemi_axes = [2.0e-4, 0.0, 2.0e-4]\n",
    );
    let e = parse_err(&text);
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_names(
        &e,
        "geometry[0].semi_axes",
        line_of(&text, "semi_axes =", 1),
    );
}

#[test]
fn bad_value_in_second_geometry_block_names_index_and_line() {
    let text = BASE.replace("count = [10, 10]", "count = [10, 0]");
    let e = parse_err(&text);
    assert_names(&e, "geometry[1].count", line_of(&text, "count =", 1));
}

/// Number after `marker` in `text`, e.g. the limit in "... the Courant limit 1.843e-4 s".
fn number_after(text: &str, marker: &str) -> f64 {
    let at = text
        .find(marker)
        .unwrap_or_else(|| panic!("no {marker:?} in {text}"))
        + marker.len();
    let tok: String = text[at..]
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+'))
        .collect();
    tok.parse()
        .unwrap_or_else(|_| panic!("not a number after {marker:?}: {tok:?} in {text}"))
}

#[test]
fn too_large_dt_names_the_courant_limit_and_its_value() {
    // Fluid height H = 5 l0 extent + l0 = 6e-4 m; U = sqrt(2 g H); Courant limit
    // 0.2 l0 / U = 1.84e-4 s. The viscous limit 0.125 l0² / ν = 1.25e-3 s is not hit.
    let dt = 5.0e-4;
    let text = BASE.replace("dt = 1.0e-5", &format!("dt = {dt:e}"));
    let sc = Scenario::from_toml(&text, "errors.toml").expect("parses");
    let l0: f64 = 1.0e-4;
    let u = (2.0 * 9.81 * 6.0 * l0).sqrt();
    let expect = 0.2 * l0 / u;
    assert!(dt > expect && dt < 0.125 * l0 * l0 / 1.0e-6);

    let err = match run::prepare(sc.clone(), false) {
        Ok(_) => panic!("dt = {dt} above the Courant limit {expect:e} was accepted"),
        Err(e) => e,
    };
    assert!(matches!(err, RunError::Unstable(_)), "{err:?}");
    let msg = err.to_string();
    assert!(msg.contains("Courant"), "{msg}");
    assert!(msg.contains("numerics.dt"), "{msg}");
    let limit = number_after(&msg, "Courant limit");
    assert!(
        (limit - expect).abs() / expect < 1e-3,
        "limit in message {limit:e}, expected {expect:e}: {msg}"
    );
    let given = number_after(&msg, "numerics.dt =");
    assert!((given - dt).abs() / dt < 1e-9, "{msg}");

    // The explicit override lets it run, and reports the same limit.
    let (_, limits) = run::prepare(sc, true).expect("override accepted");
    let c = limits
        .iter()
        .find(|l| l.name == "Courant")
        .expect("Courant limit");
    assert!(
        (c.dt_max_s - expect).abs() / expect < 1e-12,
        "{}",
        c.dt_max_s
    );
}

#[test]
fn too_large_dt_names_the_viscous_limit() {
    // A very viscous liquid (ν = 1e-2 m²/s): 0.125 l0²/ν = 1.25e-7 s, below the Courant limit.
    let text = format!(
        "{}\n[materials.syrup]\ndensity = 1000.0\nviscosity = 10.0\n",
        BASE.replace("material = \"water\"", "material = \"syrup\"")
    );
    let sc = Scenario::from_toml(&text, "errors.toml").expect("parses");
    let err = match run::prepare(sc, false) {
        Ok(_) => panic!("dt above the viscous limit was accepted"),
        Err(e) => e,
    };
    let msg = err.to_string();
    assert!(msg.contains("viscous"), "{msg}");
    let limit = number_after(&msg, "viscous limit");
    assert!((limit - 1.25e-7).abs() / 1.25e-7 < 1e-3, "{msg}");
}

#[test]
fn every_builtin_scenario_parses() {
    assert!(!builtin::SCENARIOS.is_empty());
    for (name, text) in builtin::SCENARIOS {
        assert_eq!(builtin::text(name), Some(*text));
        let sc = Scenario::from_toml(text, &format!("{name}.toml"))
            .unwrap_or_else(|e| panic!("built-in `{name}`: {e}"));
        assert_eq!(&sc.name, name, "the scenario's name matches its key");
        let loaded = builtin::load(name, &[]).unwrap_or_else(|e| panic!("load `{name}`: {e}"));
        assert_eq!(loaded.name, sc.name);
        assert!(sc.total_steps() > 0, "`{name}` runs at least one step");
    }
    assert!(builtin::text(builtin::DEFAULT).is_some());
    assert!(matches!(
        builtin::load("no-such-scenario", &[]),
        Err(ScenarioError::NotFound(_))
    ));
}

#[test]
fn every_builtin_scenario_passes_its_geometry_and_dt_checks() {
    for (name, _) in builtin::SCENARIOS {
        let sc = builtin::load(name, &[]).expect("parses");
        if let Err(e) = run::prepare(sc, false) {
            panic!("built-in `{name}` does not prepare: {e}");
        }
    }
}

/// A plate's `material` (the `adhesion` model's per-solid wetting) names its key and line
/// when the solid is unknown, and when the chosen model does not wet by material.
#[test]
fn a_plate_material_error_names_its_key_and_line() {
    let cases = [
        ("adhesion", "glas", "unknown solid `glas`"),
        ("kondo", "glass", "only the `adhesion`"),
    ];
    for (model, material, says) in cases {
        let text = BASE
            .replace(
                "steps = 1\n",
                &format!("steps = 1\n\n[wetting]\nmodel = \"{model}\"\n"),
            )
            .replace(
                "count = [10, 10]\n",
                &format!("count = [10, 10]\nmaterial = \"{material}\"\n"),
            );
        let e = parse_err(&text);
        let line = line_of(&text, &format!("material = \"{material}\""), 1);
        assert_names(&e, "geometry[1].material", line);
        assert!(e.to_string().contains(says), "{e}");
    }
}
