//! The sweep's outputs: `sweep.csv`, the Markdown table `sweep.md` with the error summary
//! per model, and the plot `sweep.png` (measured and static angles against Young's).

use super::{Case, Start};
use crate::plot::{SweepPoint, sweep_plot};
use anyhow::Result;
use std::fmt::Write as _;
use std::path::Path;

/// Whether a case ended as a measurement (at equilibrium or at its end time), not diverged.
fn measured(c: &Case) -> bool {
    matches!(c.status.as_str(), "equilibrium" | "completed")
}

/// Mean |relative error| and the signed relative error of largest magnitude, per model, over
/// the measured cases (a diverged case has no equilibrium angle; it is counted apart; a case
/// the end time cut short is measured but named as not settled).
pub fn errors(cases: &[Case], model: &str) -> Option<(f64, f64)> {
    let e: Vec<f64> = cases
        .iter()
        .filter(|c| c.model == model && c.half.is_finite() && measured(c))
        .map(Case::rel_error_half)
        .collect();
    if e.is_empty() {
        return None;
    }
    let mean = e.iter().map(|x| x.abs()).sum::<f64>() / e.len() as f64;
    let max = e
        .iter()
        .copied()
        .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m });
    Some((mean, max))
}

/// Write `sweep.csv`, `sweep.md` and `sweep.png` of `cases` into `dir`.
pub(super) fn write_outputs(dir: &Path, cases: &[Case], start: Start) -> Result<()> {
    let mut csv = String::from(
        "model,young_angle_deg,contact_angle_half_deg,contact_angle_fit_deg,contact_angle_volume_deg,rel_error_half,steps,wall_s,static_angle_deg\n",
    );
    for c in cases {
        writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{}",
            c.model,
            c.young,
            c.half,
            c.fit,
            c.volume,
            c.rel_error_half(),
            c.steps,
            c.wall_s,
            c.static_angle
        )?;
    }
    crate::io::write_atomic(&dir.join("sweep.csv"), csv.as_bytes())?;
    crate::io::write_atomic(&dir.join("sweep.md"), markdown(cases, start).as_bytes())?;
    let mut pts: Vec<SweepPoint> = cases
        .iter()
        .map(|c| SweepPoint {
            // Diverged cases are their own series: their angle is the last one measured.
            model: if measured(c) {
                c.model.clone()
            } else {
                format!("{} (diverged, last angle)", c.model)
            },
            young_deg: c.young,
            measured_deg: c.half,
        })
        .collect();
    pts.extend(cases.iter().map(|c| SweepPoint {
        model: format!("{} (static cap forces)", c.model),
        young_deg: c.young,
        measured_deg: c.static_angle,
    }));
    let from = (start == Start::Young).then_some("from Young caps");
    sweep_plot(&pts, from, &dir.join("sweep.png"))?;
    Ok(())
}

/// The Markdown table of `sweep.md`, for cases started from `start`.
pub fn markdown(cases: &[Case], start: Start) -> String {
    let mut s = format!("Start: {}.\n\n", start.describe());
    s += "| model | θ Young [°] | static θ [°] | θ/2 [°] | cap fit [°] | volume [°] | rel. error (θ/2) | steps | status | peak KE / releasable | surface work / releasable |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for c in cases {
        let _ = writeln!(
            s,
            "| {} | {:.1} | {} | {:.1} | {:.1} | {:.1} | {:+.1} % | {} | {} | {:.2} | {:.1} |",
            c.model,
            c.young,
            if c.static_angle.is_finite() {
                format!("{:.1}", c.static_angle)
            } else {
                "none".into()
            },
            c.half,
            c.fit,
            c.volume,
            100.0 * c.rel_error_half(),
            c.steps,
            c.status,
            c.energy_ratios.0,
            c.energy_ratios.1
        );
    }
    s += "\nStatic θ: the angle the model's forces hold a static lattice cap of the drop's volume \
          at, before any dynamics (virtual work of the spreading mode, \
          models::surface_tension::virtual_work; `none`: not within 20–160°).\n";
    s += "\nEnergy columns: the peak kinetic energy and the surface force's total work, each over \
          the free energy the drop can release from its start (run::energy); a physical \
          model stays below 1 in both.";
    if start == Start::Young {
        s += " From a Young cap that energy is small (the lattice cap's few degrees off Young, \
              and the weight), so the ratios are large.";
    }
    s.push('\n');
    let mut models: Vec<&str> = cases.iter().map(|c| c.model.as_str()).collect();
    models.dedup();
    s.push('\n');
    for m in models {
        let of_model: Vec<&Case> = cases.iter().filter(|c| c.model == m).collect();
        let angles = |keep: &dyn Fn(&Case) -> bool| -> Vec<String> {
            let of = of_model.iter().filter(|c| keep(c));
            of.map(|c| format!("{:.0}°", c.young)).collect()
        };
        let failed = angles(&|c| !measured(c));
        let cut = angles(&|c| c.status == "completed");
        let stats = errors(cases, m).map_or_else(
            || "no case settled".to_string(),
            |(mean, max)| {
                let n = of_model.len() - failed.len();
                let cases = if n == 1 { "case" } else { "cases" };
                let kind = if cut.is_empty() {
                    "settled"
                } else {
                    "measured"
                };
                format!(
                    "mean |relative error| {:.1} %, largest {:+.1} % over the {n} {kind} {cases}",
                    100.0 * mean,
                    100.0 * max,
                )
            },
        );
        let _ = write!(s, "- {m}: {stats}");
        if !cut.is_empty() {
            let _ = write!(
                s,
                "; not settled, cut short by the end time: {}",
                cut.join(", ")
            );
        }
        if !failed.is_empty() {
            let _ = write!(s, "; did not settle (diverged): {}", failed.join(", "));
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case(model: &str, young: f64, half: f64, status: &str) -> Case {
        Case {
            model: model.into(),
            young,
            half,
            fit: half,
            volume: half,
            steps: 100,
            wall_s: 1.0,
            status: status.into(),
            energy_ratios: (f64::NAN, f64::NAN),
            static_angle: f64::NAN,
        }
    }

    /// The per-model summary averages |θ/2 − θ_Y| / θ_Y over the measured cases only, keeps
    /// the sign of the largest error, names a case the end time cut short as not settled,
    /// and lists the diverged cases apart.
    #[test]
    fn errors_count_measured_cases_only_and_name_those_not_settled() {
        let cases = [
            case("natsume", 50.0, 55.0, "equilibrium"), // +10 %
            case("natsume", 100.0, 80.0, "completed"),  // −20 %
            case("natsume", 150.0, 60.0, "diverged"),   // −60 %, not counted
            case("kondo", 90.0, 99.0, "equilibrium"),   // +10 %
        ];
        let (mean, max) = errors(&cases, "natsume").expect("two settled cases");
        assert!((mean - 0.15).abs() < 1e-12, "{mean}");
        assert!((max + 0.20).abs() < 1e-12, "{max}");
        let (mean, max) = errors(&cases, "kondo").expect("one settled case");
        assert!((mean - 0.10).abs() < 1e-12 && (max - 0.10).abs() < 1e-12);
        assert_eq!(errors(&cases[2..3], "natsume"), None);
        let md = markdown(&cases, Start::Hemisphere);
        assert!(
            md.contains("- natsume: mean |relative error| 15.0 %, largest -20.0 % over the 2 measured cases; not settled, cut short by the end time: 100°; did not settle (diverged): 150°"),
            "{md}"
        );
        assert!(md.contains("over the 1 settled case\n"), "{md}");
        assert!(!md.contains("From a Young cap"), "{md}");
    }
}
