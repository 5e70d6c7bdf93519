//! Value checks after parsing: every impossible value is reported with its dotted key.

use super::{FIELD_NAMES, Geometry, Scenario};

type Check = Result<(), (String, String)>;

fn positive(key: &str, v: f64) -> Check {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err((key.into(), format!("must be a finite number > 0 (got {v})")))
    }
}

fn non_negative(key: &str, v: f64) -> Check {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err((key.into(), format!("must be a finite number ≥ 0 (got {v})")))
    }
}

/// Physical ranges; each refusal names the limit.
const L0_RANGE: (f64, f64) = (1e-9, 10.0);
const DT_RANGE: (f64, f64) = (1e-12, 10.0);
const DENSITY_RANGE: (f64, f64) = (1e-2, 1e5);
const VISCOSITY_MAX: f64 = 1e9;
const SURFACE_ENERGY_MAX: f64 = 10.0;
/// Largest length or coordinate of a shape or the domain [m].
const LENGTH_MAX: f64 = 1e3;

/// `lo ≤ v ≤ hi` (finite), else a message naming the range and its unit.
fn in_range(key: &str, v: f64, (lo, hi): (f64, f64), unit: &str) -> Check {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err((
            key.into(),
            format!("must be between {lo:e} and {hi:e} {unit} (got {v:e})"),
        ))
    }
}

/// A length > 0 and at most [`LENGTH_MAX`].
fn length(key: &str, v: f64) -> Check {
    positive(key, v)?;
    in_range(key, v, (0.0, LENGTH_MAX), "m")
}

/// Finite coordinates within ±[`LENGTH_MAX`].
fn coords3(key: &str, v: &[f64; 3]) -> Check {
    finite3(key, v)?;
    if v.iter().all(|x| x.abs() <= LENGTH_MAX) {
        Ok(())
    } else {
        Err((
            key.into(),
            format!("must lie within ±{LENGTH_MAX:e} m on every axis (got {v:?})"),
        ))
    }
}

fn finite3(key: &str, v: &[f64; 3]) -> Check {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err((key.into(), format!("must be finite (got {v:?})")))
    }
}

fn ordered(key: &str, min: &[f64; 3], max: &[f64; 3]) -> Check {
    coords3(&format!("{key}.min"), min)?;
    coords3(&format!("{key}.max"), max)?;
    if (0..3).all(|a| min[a] <= max[a]) {
        Ok(())
    } else {
        Err((
            format!("{key}.max"),
            format!("must be ≥ min on every axis (min {min:?}, max {max:?})"),
        ))
    }
}

/// Check every value of a parsed scenario; the first problem is returned as (key, message).
pub fn validate(sc: &Scenario) -> Check {
    if sc.name.trim().is_empty() {
        return Err(("name".into(), "must not be empty".into()));
    }
    let n = &sc.numerics;
    in_range("numerics.l0", n.l0, L0_RANGE, "m")?;
    in_range("numerics.dt", n.dt, DT_RANGE, "s")?;
    match (n.end_time, n.steps) {
        (Some(t), None) => positive("numerics.end_time", t)?,
        (None, Some(_)) => {}
        (Some(_), Some(_)) => {
            return Err((
                "numerics.steps".into(),
                "give either `steps` or `end_time`, not both".into(),
            ));
        }
        (None, None) => {
            return Err(("numerics".into(), "needs `end_time` [s] or `steps`".into()));
        }
    }
    for (k, v) in [
        ("numerics.re_grad", n.re_grad),
        ("numerics.re_lap", n.re_lap),
        ("numerics.re_nd", n.re_nd),
    ] {
        if !(v.is_finite() && v > 1.0 && v < 10.0) {
            return Err((
                k.into(),
                format!("must be between 1 and 10 (in l0), got {v}"),
            ));
        }
    }
    finite3("numerics.gravity", &n.gravity)?;
    if !(n.courant_max > 0.0 && n.courant_max <= 1.0) {
        return Err((
            "numerics.courant_max".into(),
            format!("must be in (0, 1], got {}", n.courant_max),
        ));
    }
    if let Some(v) = n.velocity_scale {
        positive("numerics.velocity_scale", v)?;
    }
    positive("numerics.blowup_courant", n.blowup_courant)?;
    if n.max_particles == Some(0) {
        return Err(("numerics.max_particles".into(), "must be ≥ 1".into()));
    }
    if !(n.neighbour_skin >= 0.0 && n.neighbour_skin <= 2.0) {
        return Err((
            "numerics.neighbour_skin".into(),
            format!(
                "must be in [0, 2] l0 (0 = search every step), got {}",
                n.neighbour_skin
            ),
        ));
    }

    let p = &sc.pressure;
    if p.solver == super::Solver::AmgCg && !cfg!(feature = "amg") {
        return Err((
            "pressure.solver".into(),
            "`amg-cg` needs nureru built with the `amg` feature".into(),
        ));
    }
    if !(p.tolerance > 0.0 && p.tolerance < 1.0) {
        return Err((
            "pressure.tolerance".into(),
            format!("must be in (0, 1), got {}", p.tolerance),
        ));
    }
    if p.max_iterations == 0 {
        return Err(("pressure.max_iterations".into(), "must be ≥ 1".into()));
    }
    non_negative("pressure.gamma_tm", p.gamma_tm)?;
    non_negative("pressure.compressibility", p.compressibility)?;
    non_negative("pressure.stabilisation", p.stabilisation)?;
    if !(p.beta > 0.0 && p.beta < 1.0) {
        return Err((
            "pressure.beta".into(),
            format!("must be in (0, 1), got {}", p.beta),
        ));
    }
    positive("pressure.marrone_h", p.marrone_h)?;
    if !(p.beta_low >= 0.0 && p.beta_low <= p.beta) {
        return Err((
            "pressure.beta_low".into(),
            format!("must be in [0, beta = {}], got {}", p.beta, p.beta_low),
        ));
    }
    for (k, v) in [
        ("pressure.collision_distance", p.collision_distance),
        (
            "pressure.wall_collision_distance",
            p.wall_collision_distance,
        ),
    ] {
        if !(v.is_finite() && (0.0..1.5).contains(&v)) {
            return Err((
                k.into(),
                format!("must be between 0 (off) and 1.5 (in l0), got {v}"),
            ));
        }
    }
    non_negative("pressure.monaghan_eps_neg", p.monaghan_eps_neg)?;
    non_negative("pressure.monaghan_eps_pos", p.monaghan_eps_pos)?;
    if !(1..=12).contains(&p.monaghan_power) {
        return Err((
            "pressure.monaghan_power".into(),
            format!("must be between 1 and 12, got {}", p.monaghan_power),
        ));
    }

    for (name, m) in &sc.materials {
        if let Some(d) = m.density {
            in_range(
                &format!("materials.{name}.density"),
                d,
                DENSITY_RANGE,
                "kg/m³",
            )?;
        }
        if let Some(v) = m.viscosity {
            let key = format!("materials.{name}.viscosity");
            in_range(&key, v, (0.0, VISCOSITY_MAX), "Pa s")?;
        }
        if let Some(v) = m.surface_tension {
            let key = format!("materials.{name}.surface_tension");
            in_range(&key, v, (0.0, SURFACE_ENERGY_MAX), "N/m")?;
        }
        if let Some(c) = m.surface_energy {
            let key = format!("materials.{name}.surface_energy");
            if !c
                .iter()
                .all(|x| x.is_finite() && (0.0..=SURFACE_ENERGY_MAX).contains(x))
            {
                return Err((
                    key,
                    format!(
                        "each component [dispersion, dipole, hydrogen bond] must be finite,                          ≥ 0 and ≤ {SURFACE_ENERGY_MAX:e} N/m (got {c:?})"
                    ),
                ));
            }
        }
    }
    let Some(liquid) = sc.material(&sc.fluid.material) else {
        return Err((
            "fluid.material".into(),
            format!(
                "unknown material `{}` (define [materials.{}] or use a built-in one)",
                sc.fluid.material, sc.fluid.material
            ),
        ));
    };
    if liquid.density.is_none() {
        return Err((
            format!("materials.{}.density", sc.fluid.material),
            "the liquid needs a density".into(),
        ));
    }
    if liquid.viscosity.is_none() {
        return Err((
            format!("materials.{}.viscosity", sc.fluid.material),
            "the liquid needs a viscosity".into(),
        ));
    }

    let m = &sc.measure;
    if m.equilibrium && !m.contact_angle {
        return Err((
            "measure.equilibrium".into(),
            "needs `contact_angle = true` (equilibrium is judged on the angle)".into(),
        ));
    }
    positive("measure.equilibrium_window", m.equilibrium_window)?;
    positive("measure.equilibrium_angle_tol", m.equilibrium_angle_tol)?;
    positive("measure.equilibrium_energy_tol", m.equilibrium_energy_tol)?;
    non_negative("measure.equilibrium_min_time", m.equilibrium_min_time)?;
    super::wetting::validate(sc, n.re_lap.max(n.re_grad).max(n.re_nd))?;
    if sc.geometry.is_empty() {
        return Err((
            "geometry".into(),
            "needs at least one [[geometry]] entry".into(),
        ));
    }
    for (i, g) in sc.geometry.iter().enumerate() {
        let key = format!("geometry[{i}]");
        match g {
            Geometry::Box { min, max } => ordered(&key, min, max)?,
            Geometry::Sphere { center, radius } | Geometry::Hemisphere { center, radius } => {
                coords3(&format!("{key}.center"), center)?;
                length(&format!("{key}.radius"), *radius)?;
            }
            Geometry::Ellipsoid { center, semi_axes } => {
                coords3(&format!("{key}.center"), center)?;
                if !semi_axes.iter().all(|s| s.is_finite() && *s > 0.0) {
                    return Err((
                        format!("{key}.semi_axes"),
                        format!("must be positive along x, y and z, got {semi_axes:?}"),
                    ));
                }
                for s in semi_axes {
                    length(&format!("{key}.semi_axes"), *s)?;
                }
            }
            Geometry::Cap {
                base_center,
                contact_angle_deg,
                radius,
                volume,
            } => {
                coords3(&format!("{key}.base_center"), base_center)?;
                if !(*contact_angle_deg > 0.0 && *contact_angle_deg < 180.0) {
                    return Err((
                        format!("{key}.contact_angle_deg"),
                        format!("must be in (0, 180) degrees, got {contact_angle_deg}"),
                    ));
                }
                match (radius, volume) {
                    (Some(r), None) => length(&format!("{key}.radius"), *r)?,
                    (None, Some(v)) => {
                        let k = format!("{key}.volume");
                        positive(&k, *v)?;
                        in_range(&k, *v, (0.0, LENGTH_MAX.powi(3)), "m³")?;
                    }
                    _ => {
                        return Err((key, "give exactly one of `radius` or `volume`".into()));
                    }
                }
            }
            Geometry::Plate {
                center,
                count,
                wall_layers,
                rotate,
                ..
            } => {
                coords3(&format!("{key}.center"), center)?;
                if count[0] == 0 || count[1] == 0 {
                    return Err((format!("{key}.count"), "must be ≥ 1 on both axes".into()));
                }
                if *wall_layers == 0 {
                    return Err((format!("{key}.wall_layers"), "must be ≥ 1".into()));
                }
                check_rotation(&key, rotate)?;
                finite3(&format!("{key}.velocity"), &g.velocity())?;
            }
            Geometry::Tank {
                min,
                max,
                wall_layers,
                rotate,
                ..
            } => {
                ordered(&key, min, max)?;
                if *wall_layers == 0 {
                    return Err((format!("{key}.wall_layers"), "must be ≥ 1".into()));
                }
                check_rotation(&key, rotate)?;
                finite3(&format!("{key}.velocity"), &g.velocity())?;
            }
        }
    }
    if let (Some(a), Some(b)) = (sc.domain.min, sc.domain.max) {
        ordered("domain", &a, &b)?;
    }
    non_negative("domain.margin", sc.domain.margin)?;
    non_negative("output.frame_interval", sc.output.frame_interval)?;
    if sc.output.series_every == 0 {
        return Err(("output.series_every".into(), "must be ≥ 1".into()));
    }
    if sc.output.zlib_level > 9 {
        return Err((
            "output.zlib_level".into(),
            format!(
                "must be 0 (uncompressed) to 9 (got {})",
                sc.output.zlib_level
            ),
        ));
    }
    if let Some(m) = &sc.output.mesh {
        m.resolve(sc.numerics.l0)
            .map_err(|e| ("output.mesh".to_string(), e.to_string()))?;
    }
    for (i, f) in sc.output.fields.iter().enumerate() {
        if !FIELD_NAMES.contains(&f.as_str()) {
            return Err((
                format!("output.fields[{i}]"),
                format!("unknown field `{f}`; known: {}", FIELD_NAMES.join(", ")),
            ));
        }
    }
    Ok(())
}

fn check_rotation(key: &str, rotate: &Option<super::Rotation>) -> Check {
    if let Some(r) = rotate {
        finite3(&format!("{key}.rotate.axis"), &r.axis)?;
        if r.axis.iter().map(|x| x * x).sum::<f64>() == 0.0 {
            return Err((format!("{key}.rotate.axis"), "must not be zero".into()));
        }
        if !r.angle_deg.is_finite() {
            return Err((format!("{key}.rotate.angle_deg"), "must be finite".into()));
        }
    }
    Ok(())
}
