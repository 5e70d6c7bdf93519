//! Materials library with three-component (Kitazaki–Hata 1972) surface free energies.
//!
//! Every interfacial quantity is derived from the dispersion / dipole / hydrogen-bond
//! components of the paper's Table 3 (docs/method.md §12); the totals printed in the paper's Table 2 are never
//! used directly (they are inconsistent for nylon, docs/method.md §12).
//!
//! - γ_sl by Kitazaki–Hata, eq. (40);
//! - the Young contact angle from eq. (5), cos θ = (γ_s − γ_sl) / γ_l;
//! - the work of adhesion W_a, eq. (28), and the spreading work W_s, eq. (33);
//! - purely dispersive synthetic solids for the 30–150° sweep, docs/method.md §12.
//!
//! All surface energies are in mJ/m² (numerically equal to mN/m).

use serde::Serialize;
use serde::ser::SerializeStruct;

/// Surface free energy split into Kitazaki–Hata components [mJ/m²] (eq. 40).
///
/// Components must be finite and non-negative; the total is their sum (docs/method.md §12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceEnergy {
    /// Dispersion component γ^d.
    pub dispersion: f64,
    /// Dipole (polar) component γ^p.
    pub dipole: f64,
    /// Hydrogen-bond component γ^h.
    pub hydrogen: f64,
}

impl SurfaceEnergy {
    /// Energy from its three components γ^d, γ^p, γ^h [mJ/m²].
    pub const fn new(dispersion: f64, dipole: f64, hydrogen: f64) -> Self {
        Self {
            dispersion,
            dipole,
            hydrogen,
        }
    }

    /// Total surface free energy γ = γ^d + γ^p + γ^h [mJ/m²] (docs/method.md §12).
    pub fn total(&self) -> f64 {
        self.dispersion + self.dipole + self.hydrogen
    }

    /// Σ_c √(γ_a^c γ_b^c) over the three components: the interaction term of eq. (40).
    /// Negative products (invalid input) count as zero instead of producing NaN.
    pub fn geometric_cross(&self, other: &SurfaceEnergy) -> f64 {
        let term = |a: f64, b: f64| (a * b).max(0.0).sqrt();
        term(self.dispersion, other.dispersion)
            + term(self.dipole, other.dipole)
            + term(self.hydrogen, other.hydrogen)
    }
}

impl Serialize for SurfaceEnergy {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut s = serializer.serialize_struct("SurfaceEnergy", 4)?;
        s.serialize_field("dispersion", &self.dispersion)?;
        s.serialize_field("dipole", &self.dipole)?;
        s.serialize_field("hydrogen", &self.hydrogen)?;
        s.serialize_field("total", &self.total())?;
        s.end()
    }
}

/// Whether a material is a liquid or a solid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// A liquid (has density and viscosity).
    Liquid,
    /// A solid surface.
    Solid,
}

/// One row of the built-in materials table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MaterialEntry {
    /// Name used on the command line (lower case, hyphenated).
    pub name: &'static str,
    /// Liquid or solid.
    pub kind: Kind,
    /// Surface free energy components [mJ/m²].
    pub energy: SurfaceEnergy,
    /// Density [kg/m³]: the liquid density, or the structure density ρ^S of a deformable solid
    /// (lotus leaf, the paper's Table 5). `None` for rigid solids.
    pub density: Option<f64>,
    /// Dynamic viscosity μ [Pa s] (liquids only).
    pub viscosity: Option<f64>,
    /// Young's modulus E^S [Pa] of a deformable solid (the paper's Table 5).
    pub youngs_modulus: Option<f64>,
    /// Poisson's ratio ν^S of a deformable solid (the paper's Table 5).
    pub poisson_ratio: Option<f64>,
    /// Where the values come from.
    pub source: &'static str,
    /// Remarks (inconsistencies in the paper, interpretations).
    pub note: Option<&'static str>,
}

/// The built-in materials: water and the paper's solids (the paper's Tables 2–3 and 5, docs/method.md §12
/// Table 5), and two probe liquids of surface-energy measurements.
pub fn library() -> Vec<MaterialEntry> {
    vec![
        MaterialEntry {
            name: "water",
            kind: Kind::Liquid,
            energy: SurfaceEnergy::new(29.1, 1.3, 42.4),
            density: Some(1000.0),
            viscosity: Some(1.0e-3),
            youngs_modulus: None,
            poisson_ratio: None,
            source: "paper Table 3 (components); rho, mu paper section 4.1 (docs/method.md section 13)",
            note: Some(
                "gamma_l = 72.8 from the components; Table 2's 72.9 is a typo (Table 5 and \
                 the paper's own gamma_sl values need 72.8, docs/method.md section 12)",
            ),
        },
        MaterialEntry {
            name: "diiodomethane",
            kind: Kind::Liquid,
            energy: SurfaceEnergy::new(46.8, 4.0, 0.0),
            density: Some(3325.0),
            viscosity: Some(2.6e-3),
            youngs_modulus: None,
            poisson_ratio: None,
            source: "components: Kitazaki & Hata 1972 (J. Adhesion Soc. Japan 8:131), a secondary \
                     quotation not checked against the original table; rho, mu: approximate \
                     handbook values at 20 C",
            note: Some(
                "a nearly dispersive liquid, the usual second probe liquid of a surface-energy \
                 measurement; two-component sets give 50.8 = 48.5 + 2.3 (Owens-Wendt 1969)",
            ),
        },
        MaterialEntry {
            name: "ethylene-glycol",
            kind: Kind::Liquid,
            energy: SurfaceEnergy::new(30.1, 0.0, 17.6),
            density: Some(1110.0),
            viscosity: Some(2.0e-2),
            youngs_modulus: None,
            poisson_ratio: None,
            source: "components: Kitazaki & Hata 1972 (J. Adhesion Soc. Japan 8:131), a secondary \
                     quotation not checked against the original table; rho, mu: Extrand 2017, \
                     Langmuir 33:12903, Table 1",
            note: Some("two-component (Owens-Wendt) sets give 47.7-48.3 mN/m in total"),
        },
        MaterialEntry {
            name: "glass",
            kind: Kind::Solid,
            energy: SurfaceEnergy::new(25.0, 21.0, 30.0),
            density: None,
            viscosity: None,
            youngs_modulus: None,
            poisson_ratio: None,
            source: "paper Table 3 (consistent with Table 2: 76.0 / 13.1 / 30 deg)",
            note: None,
        },
        MaterialEntry {
            name: "nylon",
            kind: Kind::Solid,
            energy: SurfaceEnergy::new(42.0, 1.4, 3.1),
            density: None,
            viscosity: None,
            youngs_modulus: None,
            poisson_ratio: None,
            source: "paper Table 3",
            note: Some(
                "paper Table 2 gives gamma_s = 24.4 and gamma_sl = 43.9, inconsistent with the \
                 Table-3 components (sum 46.5); nureru derives everything from the components, \
                 giving theta = 71.8 deg (paper: 71 deg), docs/method.md section 12",
            ),
        },
        MaterialEntry {
            name: "adjusted-paraffin",
            kind: Kind::Solid,
            energy: SurfaceEnergy::new(5.8, 0.0, 0.0),
            density: None,
            viscosity: None,
            youngs_modulus: None,
            poisson_ratio: None,
            source: "paper Table 3 (consistent with Table 2: 5.8 / 52.6 / 130 deg)",
            note: Some("paraffin tuned by the authors for a high contact angle"),
        },
        MaterialEntry {
            name: "lotus-leaf",
            kind: Kind::Solid,
            energy: SurfaceEnergy::new(5.8, 0.0, 0.0),
            density: Some(500.0),
            viscosity: None,
            youngs_modulus: Some(1.0e6),
            poisson_ratio: Some(0.1),
            source: "paper Table 5 (components = adjusted paraffin, Table 3)",
            note: Some("deformable structure: rho_S = 500 kg/m^3, E_S = 1 MPa, nu_S = 0.1"),
        },
    ]
}

/// Look a material up by name (case-insensitive; `_` and ` ` count as `-`).
pub fn find(name: &str) -> Option<MaterialEntry> {
    let key: String = name
        .trim()
        .chars()
        .map(|c| match c {
            '_' | ' ' => '-',
            c => c.to_ascii_lowercase(),
        })
        .collect();
    library().into_iter().find(|m| m.name == key)
}

/// Solid–liquid interfacial free energy by Kitazaki–Hata, eq. (40):
/// γ_sl = γ_s + γ_l − 2√(γ_s^d γ_l^d) − 2√(γ_s^p γ_l^p) − 2√(γ_s^h γ_l^h) [mJ/m²].
pub fn gamma_sl(solid: &SurfaceEnergy, liquid: &SurfaceEnergy) -> f64 {
    solid.total() + liquid.total() - 2.0 * solid.geometric_cross(liquid)
}

/// cos θ of Young's equation, eq. (5): cos θ = (γ_s − γ_sl) / γ_l, with γ_sl from eq. (40).
///
/// Not clamped: a value above 1 means complete wetting, below −1 non-wetting (see [`Wetting`]).
/// With eq. (40) this equals W_a/γ_l − 1 = 2 Σ√(γ_s^c γ_l^c)/γ_l − 1 (docs/method.md §12).
pub fn young_cos(solid: &SurfaceEnergy, liquid: &SurfaceEnergy) -> f64 {
    (solid.total() - gamma_sl(solid, liquid)) / liquid.total()
}

/// Wetting regime predicted by Young's equation (5).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Wetting {
    /// A droplet with a Young contact angle θ in degrees, 0 ≤ θ ≤ 180 (|cos θ| ≤ 1).
    Partial(f64),
    /// cos θ > 1: the liquid spreads completely, no droplet.
    Complete,
    /// cos θ < −1: the liquid does not wet the solid at all.
    NonWetting,
}

impl Wetting {
    /// Regime from an unclamped cos θ. Never yields NaN: a NaN input (only possible from
    /// invalid energies) is reported as [`Wetting::NonWetting`].
    pub fn from_cos(cos_theta: f64) -> Self {
        if cos_theta > 1.0 {
            Wetting::Complete
        } else if (-1.0..=1.0).contains(&cos_theta) {
            Wetting::Partial(cos_theta.acos().to_degrees())
        } else {
            Wetting::NonWetting
        }
    }

    /// The contact angle in degrees for [`Wetting::Partial`], else `None`.
    pub fn theta_deg(&self) -> Option<f64> {
        match *self {
            Wetting::Partial(t) => Some(t),
            _ => None,
        }
    }
}

/// Wetting regime of `liquid` on `solid` from eqs. (40) and (5).
/// A liquid with no surface energy (γ_l ≤ 0) wets everything: [`Wetting::Complete`].
pub fn wetting(solid: &SurfaceEnergy, liquid: &SurfaceEnergy) -> Wetting {
    if liquid.total() <= 0.0 {
        return Wetting::Complete;
    }
    Wetting::from_cos(young_cos(solid, liquid))
}

/// Work of adhesion (Dupré), eq. (28): W_a = γ_s + γ_l − γ_sl [mJ/m²].
/// Equals γ_l (1 + cos θ), eq. (29).
pub fn work_of_adhesion(solid: &SurfaceEnergy, liquid: &SurfaceEnergy) -> f64 {
    solid.total() + liquid.total() - gamma_sl(solid, liquid)
}

/// Spreading work, eq. (33): W_s = γ_s − γ_l − γ_sl [mJ/m²].
/// Equals γ_l (cos θ − 1), eq. (34).
pub fn spreading_work(solid: &SurfaceEnergy, liquid: &SurfaceEnergy) -> f64 {
    solid.total() - liquid.total() - gamma_sl(solid, liquid)
}

/// Purely dispersive solid giving Young angle `theta_deg` with `liquid`, docs/method.md §12:
/// γ_s = γ_s^d = [γ_l (1 + cos θ)]² / (4 γ_l^d), γ_s^p = γ_s^h = 0.
///
/// With eq. (40) this gives γ_s − γ_sl = γ_l cos θ exactly (eq. 5).
///
/// # Panics
/// If the liquid has no dispersion component (γ_l^d ≤ 0).
pub fn synthetic_dispersive_solid(theta_deg: f64, liquid: &SurfaceEnergy) -> SurfaceEnergy {
    assert!(
        liquid.dispersion > 0.0,
        "synthetic_dispersive_solid needs a liquid with a dispersion component"
    );
    let gl = liquid.total();
    let wa = gl * (1.0 + theta_deg.to_radians().cos());
    SurfaceEnergy::new(wa * wa / (4.0 * liquid.dispersion), 0.0, 0.0)
}

/// One solid's wetting quantities with a given liquid (eqs. 5, 28, 33, 40) [mJ/m²].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WettingRow {
    /// The solid's table entry.
    #[serde(flatten)]
    pub solid: MaterialEntry,
    /// γ_s, the sum of the solid's components.
    pub gamma_s: f64,
    /// γ_sl, eq. (40).
    pub gamma_sl: f64,
    /// cos θ, eq. (5), unclamped.
    pub young_cos: f64,
    /// Regime and angle.
    pub wetting: Wetting,
    /// Young angle [deg] when partial wetting.
    pub theta_deg: Option<f64>,
    /// W_a, eq. (28).
    pub work_of_adhesion: f64,
    /// W_s, eq. (33).
    pub spreading_work: f64,
}

/// Everything `nureru materials` shows: the liquid, every solid against it, the whole library.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MaterialsReport {
    /// The chosen liquid.
    pub liquid: MaterialEntry,
    /// Every solid of the library with the liquid.
    pub solids: Vec<WettingRow>,
    /// The full table (components and sources).
    pub materials: Vec<MaterialEntry>,
}

/// Wetting quantities of every library solid with `liquid`.
pub fn wetting_table(liquid: &SurfaceEnergy) -> Vec<WettingRow> {
    library()
        .into_iter()
        .filter(|m| m.kind == Kind::Solid)
        .map(|m| {
            let s = m.energy;
            let w = wetting(&s, liquid);
            WettingRow {
                gamma_s: s.total(),
                gamma_sl: gamma_sl(&s, liquid),
                young_cos: young_cos(&s, liquid),
                wetting: w,
                theta_deg: w.theta_deg(),
                work_of_adhesion: work_of_adhesion(&s, liquid),
                spreading_work: spreading_work(&s, liquid),
                solid: m,
            }
        })
        .collect()
}

/// The report for the liquid called `liquid_name`; `Err` lists the known liquids.
pub fn report(liquid_name: &str) -> Result<MaterialsReport, String> {
    let liquid = find(liquid_name)
        .filter(|m| m.kind == Kind::Liquid)
        .ok_or_else(|| {
            let names: Vec<&str> = library()
                .iter()
                .filter(|m| m.kind == Kind::Liquid)
                .map(|m| m.name)
                .collect();
            format!(
                "no liquid `{liquid_name}` in the materials library (liquids: {})",
                names.join(", ")
            )
        })?;
    Ok(MaterialsReport {
        solids: wetting_table(&liquid.energy),
        liquid,
        materials: library(),
    })
}

/// Plain-text rendering of a [`MaterialsReport`] (what `nureru materials` prints).
pub fn render_text(r: &MaterialsReport) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let l = &r.liquid;
    let _ = writeln!(
        out,
        "liquid {}: gamma_l = {:.2} mJ/m^2 (d {:.1}, p {:.1}, h {:.1}){}{}",
        l.name,
        l.energy.total(),
        l.energy.dispersion,
        l.energy.dipole,
        l.energy.hydrogen,
        l.density
            .map(|v| format!(", rho {v} kg/m^3"))
            .unwrap_or_default(),
        l.viscosity
            .map(|v| format!(", mu {v:e} Pa s"))
            .unwrap_or_default(),
    );
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "{:<18} {:>7} {:>7} {:>7} {:>7} {:>8} {:>18} {:>8} {:>8}",
        "solid",
        "gamma_d",
        "gamma_p",
        "gamma_h",
        "gamma_s",
        "gamma_sl",
        "Young angle",
        "W_a",
        "W_s"
    );
    for row in &r.solids {
        let e = &row.solid.energy;
        let angle = match row.wetting {
            Wetting::Partial(t) => format!("{t:.2} deg"),
            Wetting::Complete => "complete wetting".to_string(),
            Wetting::NonWetting => "non-wetting".to_string(),
        };
        let _ = writeln!(
            out,
            "{:<18} {:>7.1} {:>7.1} {:>7.1} {:>7.2} {:>8.2} {:>18} {:>8.2} {:>8.2}",
            row.solid.name,
            e.dispersion,
            e.dipole,
            e.hydrogen,
            row.gamma_s,
            row.gamma_sl,
            angle,
            row.work_of_adhesion,
            row.spreading_work
        );
    }
    let _ = writeln!(
        out,
        "\n(mJ/m^2; gamma_sl eq. 40, Young angle eq. 5, W_a eq. 28, W_s eq. 33; docs/method.md section 12)"
    );
    let _ = writeln!(out, "\nsources and notes:");
    for m in &r.materials {
        let _ = writeln!(out, "  {:<18} {}", m.name, m.source);
        if let Some(n) = m.note {
            let _ = writeln!(out, "  {:<18} note: {n}", "");
        }
    }
    out
}
