//! Geometry errors found after parsing, when the particles are built (`Simulation::new`),
//! mapped back to the scenario's lines with `Scenario::error_at`: no fluid, a fluid shape
//! without lattice points, fluid overlapping a solid (on or off the lattice, rotated).

mod common;

use common::{BASE, geometry_blocks};
use nureru::scenario::Scenario;

#[test]
fn fluid_free_scenario_is_a_geometry_error_at_the_geometry_block() {
    // Only the plate is left.
    let text = BASE.replace(
        "type = \"box\"\nmin = [0.0, 0.0, 0.0]\nmax = [5.0e-4, 5.0e-4, 5.0e-4]\n\n[[geometry]]\n",
        "",
    );
    assert!(!text.contains("box"));
    let sc = Scenario::from_toml(&text, "errors.toml").expect("parses: the check is geometric");
    let Err((key, msg)) = nureru::run::simulation(&sc) else {
        panic!("a scenario without fluid must not build");
    };
    assert!(key.starts_with("geometry"), "key {key}: {msg}");
    let e = sc.error_at(&key, msg);
    let blocks = geometry_blocks(&text);
    assert_eq!(blocks.len(), 1);
    let line = e.line().expect("a line");
    assert!(
        blocks[0].contains(&line),
        "line {line} not in the [[geometry]] block {:?}: {e}",
        blocks[0]
    );
    assert!(e.to_string().contains(&key), "{e}");
}

#[test]
fn fluid_shape_without_lattice_points_is_an_error_at_its_block() {
    // A sphere of radius 0.3 l0 centred half-way between lattice points holds no point.
    let text = BASE.replace(
        "type = \"box\"\nmin = [0.0, 0.0, 0.0]\nmax = [5.0e-4, 5.0e-4, 5.0e-4]\n",
        "type = \"sphere\"\ncenter = [0.5e-4, 0.5e-4, 0.5e-4]\nradius = 0.3e-4\n",
    );
    let sc = Scenario::from_toml(&text, "errors.toml").expect("parses");
    let Err((key, msg)) = nureru::run::simulation(&sc) else {
        panic!("an empty fluid shape must not build");
    };
    assert_eq!(key, "geometry[0]", "{msg}");
    let e = sc.error_at(&key, msg);
    let line = e.line().expect("a line");
    assert!(
        geometry_blocks(&text)[0].contains(&line),
        "line {line}: {e}"
    );
}

#[test]
fn fluid_overlapping_a_plate_is_an_error_at_the_fluid_block() {
    // The box reaches down to z = -3 l0, through the plate's top layers (z = -1 .. -4 l0).
    let text = BASE.replace("min = [0.0, 0.0, 0.0]", "min = [0.0, 0.0, -3.0e-4]");
    let sc = Scenario::from_toml(&text, "errors.toml").expect("parses");
    let Err((key, msg)) = nureru::run::simulation(&sc) else {
        panic!("fluid inside the plate must not build");
    };
    assert_eq!(key, "geometry[0]", "{msg}");
    assert!(msg.contains("geometry[1]"), "names the solid: {msg}");
    let e = sc.error_at(&key, msg);
    let line = e.line().expect("a line");
    let blocks = geometry_blocks(&text);
    assert!(
        blocks[0].contains(&line),
        "line {line} not in {:?}: {e}",
        blocks[0]
    );
    assert!(e.to_string().contains("geometry[0]"), "{e}");

    // Same with the blocks swapped: the error follows the fluid block to its new line.
    let split = text.find("[[geometry]]").unwrap();
    let plate_at = text.rfind("[[geometry]]").unwrap();
    let (head, fluid_block, plate) = (&text[..split], &text[split..plate_at], &text[plate_at..]);
    let swapped = format!("{head}{plate}\n{}", fluid_block.trim_end());
    let sc = Scenario::from_toml(&swapped, "errors.toml").expect("parses");
    let Err((key, msg)) = nureru::run::simulation(&sc) else {
        panic!("fluid inside the plate must not build");
    };
    assert_eq!(key, "geometry[1]", "{msg}");
    let e = sc.error_at(&key, msg);
    let line = e.line().expect("a line");
    let blocks = geometry_blocks(&swapped);
    assert_eq!(blocks.len(), 2);
    assert!(
        blocks[1].contains(&line),
        "line {line} not in {:?}: {e}",
        blocks[1]
    );
}

/// A plate centred half a spacing off the lattice: its particles sit at (i + ½) l0 in x and
/// y, so a fluid box cut through it has every fluid particle 0.707 l0 from four solid
/// particles, inside the plate. A distance test (closer than l0/2) would miss this; the
/// cube-against-cube test of geometry::build catches it.
#[test]
fn fluid_overlapping_an_off_lattice_plate_is_an_error() {
    let text = BASE
        .replace("min = [0.0, 0.0, 0.0]", "min = [0.0, 0.0, -3.0e-4]")
        .replace(
            "center = [2.0e-4, 2.0e-4, -1.0e-4]",
            "center = [2.5e-4, 2.5e-4, -1.0e-4]",
        );
    let sc = Scenario::from_toml(&text, "errors.toml").expect("parses");
    match nureru::run::simulation(&sc) {
        Err((key, msg)) => assert_eq!(key, "geometry[0]", "{msg}"),
        Ok(sim) => panic!(
            "fluid inside an off-lattice plate was accepted ({} fluid particles)",
            sim.particles.n_fluid()
        ),
    }
}

/// A one-particle plate one spacing beside the fluid box (at x = -l0, next to the fluid
/// particle at the origin): unturned, the cubes touch and the scenario builds; turned 45°
/// about z in place, its cube reaches 0.707 l0 (max norm, in its own frame) towards that
/// fluid particle and overlaps it, although the world-frame max-norm distance is still l0.
#[test]
fn fluid_overlapping_a_rotated_solid_is_measured_in_the_solids_frame() {
    let plate = "type = \"plate\"\ncenter = [2.0e-4, 2.0e-4, -1.0e-4]\ncount = [10, 10]\n";
    let single = "type = \"plate\"\ncenter = [-1.0e-4, 0.0, 0.0]\ncount = [1, 1]\n\
                  wall_layers = 1\ndummy_layers = 0\n";
    let text = BASE.replace(plate, single);
    assert!(text.contains("count = [1, 1]"));
    let sim = nureru::run::simulation(&Scenario::from_toml(&text, "errors.toml").expect("parses"))
        .unwrap_or_else(|(k, m)| panic!("the exact l0 gap must build: {k}: {m}"));
    assert_eq!(sim.particles.len(), 216 + 1);

    let turned = text.replace(
        "dummy_layers = 0\n",
        "dummy_layers = 0\nrotate = { axis = [0.0, 0.0, 1.0], angle_deg = 45.0, \
         pivot = [-1.0e-4, 0.0, 0.0] }\n",
    );
    let sc = Scenario::from_toml(&turned, "errors.toml").expect("parses");
    match nureru::run::simulation(&sc) {
        Err((key, msg)) => {
            assert_eq!(key, "geometry[0]", "{msg}");
            assert!(msg.contains("geometry[1]"), "{msg}");
        }
        Ok(_) => panic!("fluid inside a turned solid particle was accepted"),
    }

    // The base plate turned a quarter turn about its centre stays on the lattice, one
    // spacing below the fluid: accepted.
    let quarter = BASE.replace(
        "count = [10, 10]\n",
        "count = [10, 10]\nrotate = { axis = [0.0, 0.0, 1.0], angle_deg = 90.0, \
         pivot = [2.0e-4, 2.0e-4, -1.0e-4] }\n",
    );
    let sc = Scenario::from_toml(&quarter, "errors.toml").expect("parses");
    let sim = nureru::run::simulation(&sc).unwrap_or_else(|(k, m)| panic!("{k}: {m}"));
    assert_eq!(sim.particles.len(), 216 + 400);
}
