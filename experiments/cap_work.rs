//! Diagnostic: which contact angle does a wetting model's force field want on a static
//! lattice cap, before any dynamics? Prints `Q / (2π a² γ_l)` of the spreading mode
//! ([`nureru::models::surface_tension::virtual_work`]) for caps of 20–160° on solids of Young
//! angle 30–150°, next to the continuum value cos θ_Y − cos θ, and each column's preferred
//! angle (where Q turns from negative to positive).
//!
//! `cargo run --release --example cap_work -- [natsume|kondo|adhesion|readings|dry-wet] [key=value ...]` with
//! keys of the `[wetting]` table that change the force (`heaviside_width`,
//! `r_wn`, `re_st`, ...).
//!
//! `readings` tries every reading of which neighbours the three potential forces of eqs.
//! (30), (31) and (35) sum over (liquid, solid or both, for each of F^s, F^l and F^sl), with
//! and without the wall-normal projection of eq. (32), each with eq. (37) along F_i or along
//! n^in with F_i·n^in (`(F.n)n`, its first line: `eq37_direction = "normal"`), and prints
//! each one's preferred angles (docs/method.md §11.4 is `solid / liquid / solid`, projected, along F_i:
//! the `natsume` model). `dry-wet` does the same with F^s and F^sl each over all solid
//! neighbours, the dry ones (outside the drop's base circle) or the wetted ones (under it),
//! F^l over liquid, solid or both: a reading where the solid's energies can pull the contact
//! line along the wall (γ_s ahead of it, γ_sl behind it), which on a flat wall they cannot
//! when F^s and F^sl sum over the whole solid.
use nureru::models::surface_tension::classify::{Local, WetClass};
use nureru::models::surface_tension::kondo2007::g;
use nureru::models::surface_tension::natsume2022::NatsumeParams;
use nureru::models::surface_tension::natsume2022::{
    Energies, along_normal_part, combine, heaviside,
};
use nureru::models::surface_tension::virtual_work::{
    CapOnPlate, REFERENCE_RADIUS, cap_angles, exact_spreading_work, preferred_angle,
    synthetic_energies,
};
use nureru::particles::Vec3;

/// Neighbours a potential force of eq. (31) sums over.
#[derive(Clone, Copy)]
enum Set {
    Liquid,
    Solid,
    Both,
    /// Solid neighbours not under the drop (outside the base radius).
    Dry,
    /// Solid neighbours under the drop.
    Wet,
}

impl Set {
    const ALL: [Set; 3] = [Set::Liquid, Set::Solid, Set::Both];

    fn name(self) -> &'static str {
        match self {
            Set::Liquid => "liquid",
            Set::Solid => "solid",
            Set::Both => "both",
            Set::Dry => "dry",
            Set::Wet => "wet",
        }
    }

    /// Σ g e_ij over the set (I4), from the classification's two sums and the (dry, wet)
    /// split of the solid sum.
    fn sum(self, l: &Local, (dry, wet): DryWet) -> Vec3 {
        match self {
            Set::Liquid => l.s_l,
            Set::Solid => l.s_w,
            Set::Both => l.s_l + l.s_w,
            Set::Dry => dry,
            Set::Wet => wet,
        }
    }
}

/// (dry, wet) solid sums of one liquid particle.
type DryWet = (Vec3, Vec3);

/// The solid sum of every liquid particle of `cap` split into solid neighbours outside and
/// inside the drop's base circle (dry and wetted solid).
fn dry_wet_sums(cap: &CapOnPlate, re: f64) -> Vec<DryWet> {
    let a2 = cap.base_radius * cap.base_radius;
    (0..cap.n_fluid)
        .map(|i| {
            let p = cap.pos[i];
            let (mut dry, mut wet) = (Vec3::zeros(), Vec3::zeros());
            for (q, k) in cap.pos.iter().zip(&cap.kind).skip(cap.n_fluid) {
                debug_assert!(*k != nureru::particles::Kind::Fluid);
                let r = q - p;
                let d = r.norm();
                if d > re || d == 0.0 {
                    continue;
                }
                let e = r * (g(d, 1.0, re) / d);
                if q.x * q.x + q.y * q.y < a2 {
                    wet += e;
                } else {
                    dry += e;
                }
            }
            (dry, wet)
        })
        .collect()
}

/// One reading of eqs. (30)–(36): the sets of F^s, F^l and F^sl, whether eq. (32) keeps
/// only F^a's wall-normal part, and whether eq. (37) acts along n^in with F_i·n^in.
#[derive(Clone, Copy)]
struct Reading {
    s: Set,
    l: Set,
    sl: Set,
    projected: bool,
    along_normal: bool,
}

impl Reading {
    /// F_i of eq. (36) for a wetting target (common scale K = 1), F^l for an outer particle.
    fn force(&self, l: &Local, dw: DryWet, e: &Energies, alpha0: f64, dx: f64) -> Option<Vec3> {
        match l.class {
            WetClass::Target => {
                let f = [
                    self.s.sum(l, dw) * e.gamma_s,
                    self.l.sum(l, dw) * e.gamma_l,
                    self.sl.sum(l, dw) * e.gamma_sl,
                ];
                let h = heaviside(l.alpha_ratio(alpha0), dx);
                let f = combine(f, &l.n_wall, h, self.projected);
                Some(if self.along_normal {
                    along_normal_part(f, &l.n_in())
                } else {
                    f
                })
            }
            WetClass::Outer => Some(l.s_l * e.gamma_l),
            _ => None,
        }
    }
}

/// Preferred angles of every reading on solids of `youngs`, sorted by the largest miss.
fn scan_readings(spec: &NatsumeParams, youngs: &[f64], split: bool) {
    let caps: Vec<(f64, CapOnPlate, Vec<DryWet>)> = cap_angles()
        .into_iter()
        .map(|t| {
            let c = CapOnPlate::new(t, REFERENCE_RADIUS, &spec.cap_reading());
            // Only the dry-wet scan reads the split (a brute-force pass over the plate).
            let dw = if split {
                dry_wet_sums(&c, spec.re_st)
            } else {
                Vec::new()
            };
            (t, c, dw)
        })
        .collect();
    let mut rows = Vec::new();
    let dry_wet = [Set::Solid, Set::Dry, Set::Wet];
    for (projected, along_normal) in [(true, false), (false, false), (true, true), (false, true)] {
        for s in if split { &dry_wet[..] } else { &Set::ALL[..] } {
            for l in Set::ALL {
                for sl in if split { &dry_wet[..] } else { &Set::ALL[..] } {
                    let (s, sl) = (*s, *sl);
                    let r = Reading {
                        s,
                        l,
                        sl,
                        projected,
                        along_normal,
                    };
                    let angles: Vec<Option<f64>> = youngs
                        .iter()
                        .map(|&y| {
                            let e = synthetic_energies(y);
                            let q: Vec<(f64, f64)> = caps
                                .iter()
                                .map(|(t, c, dw)| {
                                    let f = c.eq37_forces(|i, loc| {
                                        r.force(
                                            loc,
                                            dw.get(i).copied().unwrap_or_default(),
                                            &e,
                                            c.alpha0(),
                                            spec.heaviside_width,
                                        )
                                    });
                                    (*t, c.spreading_work(&f))
                                })
                                .collect();
                            preferred_angle(&q)
                        })
                        .collect();
                    // A solid whose Q keeps its sign counts as a 90° miss.
                    let miss = angles
                        .iter()
                        .zip(youngs)
                        .map(|(a, y)| a.map_or(90.0, |a| (a - y).abs()))
                        .fold(0.0, f64::max);
                    rows.push((miss, r, angles));
                }
            }
        }
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    println!(
        "preferred angle [deg] of each reading (eq. 37, Dx = {})",
        spec.heaviside_width
    );
    print!("{:<48}", "F^s / F^l / F^sl over, eq. (32)");
    for y in youngs {
        print!(" θ_Y={y:<4}");
    }
    println!("  largest miss");
    for (miss, r, angles) in rows {
        let name = format!(
            "{} / {} / {}, {}",
            r.s.name(),
            r.l.name(),
            r.sl.name(),
            match (r.projected, r.along_normal) {
                (true, false) => "normal part",
                (false, false) => "whole F^a",
                (true, true) => "normal part, (F.n)n",
                (false, true) => "whole F^a, (F.n)n",
            }
        );
        print!("{name:<48}");
        for a in angles {
            match a {
                Some(a) => print!(" {a:8.1}"),
                None => print!(" {:>8}", "none"),
            }
        }
        println!("  {miss:6.1}");
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let model = args.next().unwrap_or_else(|| "natsume".into());
    let mut table = toml::Table::try_from(NatsumeParams::default())?;
    for kv in args {
        let (k, v) = kv
            .split_once('=')
            .ok_or(format!("expected key=value, got {kv}"))?;
        let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {v}"))?["v"].clone();
        table.insert(k.to_string(), value);
    }
    let spec: NatsumeParams = table.try_into()?;
    let youngs = [30.0, 60.0, 90.0, 120.0, 150.0];
    if model == "readings" || model == "dry-wet" {
        scan_readings(&spec, &youngs, model == "dry-wet");
        return Ok(());
    }
    println!("{model}: Q / (2π a² γ_l) for caps of angle θ (rows) on solids of Young angle θ_Y");
    print!("    θ");
    for y in youngs {
        print!("  θ_Y={y:<3}  exact");
    }
    println!();
    let mut columns = vec![Vec::new(); youngs.len()];
    for theta in cap_angles() {
        let cap = CapOnPlate::new(theta, REFERENCE_RADIUS, &spec.cap_reading());
        print!("{theta:5.0}");
        for (col, &y) in columns.iter_mut().zip(&youngs) {
            let f = match model.as_str() {
                "kondo" => cap.kondo_forces(y),
                "adhesion" => cap.adhesion_forces(y),
                _ => cap.natsume_forces(&spec.cap_reading(), y),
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
