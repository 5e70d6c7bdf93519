//! Diagnostic: which contact angle does a wetting model's force field want on a static
//! lattice cap, before any dynamics? Prints `Q / (2π a² γ_l)` of the spreading mode
//! ([`nureru::models::surface_tension::virtual_work`]) for caps of 20–160° on solids of Young
//! angle 30–150°, next to the continuum value cos θ_Y − cos θ, and each column's preferred
//! angle (where Q turns from negative to positive).
//!
//! `cargo run --release --example cap_work -- [natsume|kondo] [key=value ...]` with keys of
//! the `[wetting]` table that change the force (`heaviside_width`, `smooth_curvature`,
//! `r_wn`, `re_st`, ...).
use nureru::models::surface_tension::virtual_work::{
    CapOnPlate, REFERENCE_RADIUS, cap_angles, exact_spreading_work, preferred_angle,
};
use nureru::scenario::wetting::WettingSpec;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let model = args.next().unwrap_or_else(|| "natsume".into());
    let mut table = toml::Table::try_from(WettingSpec::default())?;
    for kv in args {
        let (k, v) = kv
            .split_once('=')
            .ok_or(format!("expected key=value, got {kv}"))?;
        let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {v}"))?["v"].clone();
        table.insert(k.to_string(), value);
    }
    let spec: WettingSpec = table.try_into()?;
    let youngs = [30.0, 60.0, 90.0, 120.0, 150.0];
    println!("{model}: Q / (2π a² γ_l) for caps of angle θ (rows) on solids of Young angle θ_Y");
    print!("    θ");
    for y in youngs {
        print!("  θ_Y={y:<3}  exact");
    }
    println!();
    let mut columns = vec![Vec::new(); youngs.len()];
    for theta in cap_angles() {
        let cap = CapOnPlate::new(theta, REFERENCE_RADIUS, &spec);
        print!("{theta:5.0}");
        for (col, &y) in columns.iter_mut().zip(&youngs) {
            let f = match model.as_str() {
                "kondo" => cap.kondo_forces(y),
                _ => cap.natsume_forces(&spec, y),
            };
            let q = cap.spreading_work(&f);
            col.push((theta, q));
            print!(" {q:+8.3} {:+6.3}", exact_spreading_work(theta, y));
        }
        println!();
    }
    print!("preferred angle:");
    for (col, y) in columns.iter().zip(youngs) {
        match preferred_angle(col) {
            Some(t) => print!("  θ_Y {y:.0}° → {t:.1}°"),
            None => print!("  θ_Y {y:.0}° → none in 20–160°"),
        }
    }
    println!();
    Ok(())
}
