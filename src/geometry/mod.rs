//! Initial particles from scenario shapes, on the global cubic lattice `l0·(i, j, k)`.
//!
//! Fluid shapes (box, sphere, ellipsoid, hemisphere, cap) select lattice points; solids
//! (plate, tank) put `wall_layers` wall layers next to the fluid space and `dummy_layers`
//! dummy layers behind them (docs/method.md §2), optionally rotated as a rigid body. Overlapping
//! fluid shapes merge; fluid overlapping a solid is an error: each particle stands for a cube
//! of side l0, and a fluid particle overlaps a solid particle when their max-norm (Chebyshev)
//! distance, measured in the solid's own unrotated frame, is below l0 (an exact gap of l0 is
//! fine).

use crate::interrupt;
use crate::particles::{Kind, Vec3};
use crate::scenario::{Geometry, Rotation, Scenario};
use nalgebra::{Rotation3, Unit};
use std::collections::{HashMap, HashSet};

/// Tolerance in lattice units for inclusion tests (points exactly on a boundary).
const EPS: f64 = 1e-6;

/// The initial particle sets and the simulation box.
#[derive(Debug, Clone)]
pub struct Built {
    /// Fluid positions.
    pub fluid: Vec<Vec3>,
    /// Solid positions with kind (wall or dummy).
    pub solid: Vec<(Vec3, Kind)>,
    /// The `[[geometry]]` entry each solid particle comes from (same order as `solid`).
    pub solid_shape: Vec<usize>,
    /// Prescribed velocity of each solid particle, its shape's (empty when none moves).
    pub solid_velocity: Vec<Vec3>,
    /// Lower corner of the domain.
    pub domain_min: Vec3,
    /// Upper corner of the domain.
    pub domain_max: Vec3,
}

type Key = [i64; 3];

fn key_of(p: &Vec3, l0: f64) -> Key {
    [0, 1, 2].map(|a| (p[a] / l0).round() as i64)
}

fn at(k: Key, l0: f64) -> Vec3 {
    Vec3::new(k[0] as f64 * l0, k[1] as f64 * l0, k[2] as f64 * l0)
}

/// Lattice index range covering `[lo, hi]` (inclusive, with tolerance).
fn range(lo: f64, hi: f64, l0: f64) -> std::ops::RangeInclusive<i64> {
    ((lo / l0 - EPS).ceil() as i64)..=((hi / l0 + EPS).floor() as i64)
}

/// Lattice points inside a ball of radius `r` about `c` (strict, docs/method.md §13) with a filter.
fn ball(c: Vec3, r: f64, l0: f64, keep: impl Fn(&Vec3) -> bool) -> Vec<Key> {
    let mut out = Vec::new();
    let rr = (r / l0) * (r / l0) - EPS;
    let plane = range(c.y - r, c.y + r, l0).count() * range(c.x - r, c.x + r, l0).count();
    for (n, k) in range(c.z - r, c.z + r, l0).enumerate() {
        if interrupt::stop_after(n * plane) {
            break; // `build` reports it
        }
        for j in range(c.y - r, c.y + r, l0) {
            for i in range(c.x - r, c.x + r, l0) {
                let p = at([i, j, k], l0);
                if ((p - c) / l0).norm_squared() < rr && keep(&p) {
                    out.push([i, j, k]);
                }
            }
        }
    }
    out
}

fn v3(a: &[f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

/// Fluid lattice points of one fluid shape (None for solids).
fn fluid_points(g: &Geometry, l0: f64) -> Option<Vec<Key>> {
    Some(match g {
        Geometry::Box { min, max } => {
            let mut out = Vec::new();
            for k in range(min[2], max[2], l0) {
                if interrupt::stop_after(out.len()) {
                    break; // `build` reports it
                }
                for j in range(min[1], max[1], l0) {
                    for i in range(min[0], max[0], l0) {
                        out.push([i, j, k]);
                    }
                }
            }
            out
        }
        Geometry::Sphere { center, radius } => ball(v3(center), *radius, l0, |_| true),
        Geometry::Ellipsoid { center, semi_axes } => {
            let c = v3(center);
            let s = v3(semi_axes);
            // The ellipsoid in lattice units is the unit ball of p ↦ (p − c) ⊘ s.
            ball(c, s.max(), l0, |p| {
                ((p - c).component_div(&s)).norm_squared() < 1.0 - EPS
            })
        }
        Geometry::Hemisphere { center, radius } => {
            let c = v3(center);
            ball(c, *radius, l0, |p| p.z >= c.z - EPS * l0)
        }
        Geometry::Cap {
            base_center,
            contact_angle_deg,
            radius,
            volume,
        } => {
            let b = v3(base_center);
            let th = contact_angle_deg.to_radians();
            let r = match (radius, volume) {
                (Some(r), _) => *r,
                (None, Some(v)) => cap_radius(*v, th),
                (None, None) => return Some(Vec::new()),
            };
            let c = b - Vec3::new(0.0, 0.0, r * th.cos());
            ball(c, r, l0, |p| p.z >= b.z - EPS * l0)
        }
        Geometry::Plate { .. } | Geometry::Tank { .. } => return None,
    })
}

pub use crate::cap::cap_radius;

/// The interval `[lo, hi]` of `x · dir` over a shape's points, from its analytic bounds (the
/// exact support of a sphere or ellipsoid, the bounding box of a box, hemisphere or cap);
/// None for solids and a cap without size.
fn support_along(g: &Geometry, dir: &Vec3) -> Option<(f64, f64)> {
    let boxed = |lo: Vec3, hi: Vec3| {
        let (c, h) = ((lo + hi) * 0.5, (hi - lo) * 0.5);
        let r = h.x.abs() * dir.x.abs() + h.y.abs() * dir.y.abs() + h.z.abs() * dir.z.abs();
        (c.dot(dir) - r, c.dot(dir) + r)
    };
    Some(match g {
        Geometry::Box { min, max } => boxed(v3(min), v3(max)),
        Geometry::Sphere { center, radius } => {
            let c = v3(center).dot(dir);
            (c - radius, c + radius)
        }
        Geometry::Ellipsoid { center, semi_axes } => {
            let r = v3(semi_axes).component_mul(dir).norm();
            let c = v3(center).dot(dir);
            (c - r, c + r)
        }
        Geometry::Hemisphere { center, radius } => {
            let c = v3(center);
            let r = Vec3::new(*radius, *radius, 0.0);
            boxed(c - r, c + r + Vec3::new(0.0, 0.0, *radius))
        }
        Geometry::Cap {
            base_center,
            contact_angle_deg,
            radius,
            volume,
        } => {
            let (b, th) = (v3(base_center), contact_angle_deg.to_radians());
            let r = match (radius, volume) {
                (Some(r), _) => *r,
                (None, Some(v)) => cap_radius(*v, th),
                (None, None) => return None,
            };
            // The base circle's radius below 90°, the sphere's above.
            let a = if th < std::f64::consts::FRAC_PI_2 {
                r * th.sin()
            } else {
                r
            };
            let top = r * (1.0 - th.cos());
            boxed(b - Vec3::new(a, a, 0.0), b + Vec3::new(a, a, top))
        }
        Geometry::Plate { .. } | Geometry::Tank { .. } => return None,
    })
}

/// The extent of the scenario's fluid along the unit vector `dir` from the shapes'
/// analytic bounds, before anything is built: at least the extent of the fluid particles'
/// centres (each lies inside its shape). 0 without a fluid shape.
pub fn fluid_extent_along(sc: &Scenario, dir: &Vec3) -> f64 {
    let (lo, hi) = sc
        .geometry
        .iter()
        .filter_map(|g| support_along(g, dir))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (a, b)| {
            (lo.min(a), hi.max(b))
        });
    if hi >= lo { hi - lo } else { 0.0 }
}

/// Solid particles of a plate or tank (None for fluid shapes).
/// Solid particles of one shape and the shape's rotation.
type SolidShape<'a> = (Vec<(Vec3, Kind)>, &'a Option<Rotation>);

fn solid_points(g: &Geometry, l0: f64) -> Option<SolidShape<'_>> {
    let layer_kind = |d: u32, walls: u32| if d <= walls { Kind::Wall } else { Kind::Dummy };
    match g {
        Geometry::Plate {
            center,
            count,
            wall_layers,
            dummy_layers,
            rotate,
            ..
        } => {
            let c = v3(center);
            let mut out = Vec::new();
            for layer in 0..(wall_layers + dummy_layers) {
                for j in 0..count[1] as i64 {
                    if interrupt::stop_after(out.len()) {
                        break; // `build` reports it
                    }
                    for i in 0..count[0] as i64 {
                        let dx = (i - count[0] as i64 / 2) as f64 * l0;
                        let dy = (j - count[1] as i64 / 2) as f64 * l0;
                        let p = c + Vec3::new(dx, dy, -(layer as f64) * l0);
                        out.push((p, layer_kind(layer + 1, *wall_layers)));
                    }
                }
            }
            Some((out, rotate))
        }
        Geometry::Tank {
            min,
            max,
            wall_layers,
            dummy_layers,
            closed,
            rotate,
            ..
        } => {
            let lo: Key = [0, 1, 2].map(|a| (min[a] / l0 - EPS).ceil() as i64);
            let hi: Key = [0, 1, 2].map(|a| (max[a] / l0 + EPS).floor() as i64);
            let t = (wall_layers + dummy_layers) as i64;
            let top = if *closed { hi[2] + t } else { hi[2] };
            let mut out = Vec::new();
            let row = (hi[0] - lo[0] + 2 * t + 1).max(0) as usize;
            let mut scanned = 0usize;
            for k in (lo[2] - t)..=top {
                for j in (lo[1] - t)..=(hi[1] + t) {
                    scanned += row;
                    if interrupt::stop_after(scanned) {
                        break; // `build` reports it
                    }
                    for i in (lo[0] - t)..=(hi[0] + t) {
                        let idx = [i, j, k];
                        let d = (0..3)
                            .map(|a| {
                                let above = if a == 2 && !*closed {
                                    0
                                } else {
                                    idx[a] - hi[a]
                                };
                                (lo[a] - idx[a]).max(above).max(0)
                            })
                            .max()
                            .unwrap_or(0);
                        if d > 0 {
                            out.push((at(idx, l0), layer_kind(d as u32, *wall_layers)));
                        }
                    }
                }
            }
            Some((out, rotate))
        }
        _ => None,
    }
}

/// The rigid rotation of a solid shape.
fn rotation_of(r: &Rotation) -> Rotation3<f64> {
    let axis = Unit::new_normalize(v3(&r.axis));
    Rotation3::from_axis_angle(&axis, r.angle_deg.to_radians())
}

fn rotate(points: &mut [(Vec3, Kind)], r: &Rotation) {
    let rot = rotation_of(r);
    let pivot = v3(&r.pivot);
    for (p, _) in points.iter_mut() {
        *p = pivot + rot * (*p - pivot);
    }
}

/// Items between two looks at the interruption flag in the build's long loops.
const CHECK_EVERY: usize = interrupt::CHECK_EVERY;

/// Fraction of l0 below which the max-norm distance of a fluid and a solid particle counts as
/// an overlap (just below 1, so that the exact l0 gap of lattice-aligned solids is accepted).
const OVERLAP: f64 = 1.0 - 1e-6;

/// Max-norm distance from solid particle `s` to point `p`, in the solid's unrotated frame.
fn chebyshev(p: &Vec3, s: &Vec3, rot: Option<&Rotation3<f64>>) -> f64 {
    let d = p - s;
    let d = rot.map_or(d, |r| r.inverse_transform_vector(&d));
    d.amax()
}

/// Build all particles of a scenario. Errors are (dotted key, message); an interruption
/// ([`crate::interrupt`]) stops the build within one lattice row and returns
/// `(interrupt::KEY, ..)`.
pub fn build(sc: &Scenario) -> Result<Built, (String, String)> {
    let l0 = sc.numerics.l0;
    let mut fluid_keys: Vec<(Key, usize)> = Vec::new();
    let mut seen: HashSet<Key> = HashSet::new();
    let mut solid: Vec<(Vec3, Kind, usize)> = Vec::new();
    let mut solid_at: HashMap<Key, usize> = HashMap::new();
    // Rotation of each geometry entry (None: unrotated or fluid).
    let mut rotation: Vec<Option<Rotation3<f64>>> = vec![None; sc.geometry.len()];
    let made = |f: &[(Key, usize)], s: &[(Vec3, Kind, usize)]| f.len() + s.len();
    for (gi, g) in sc.geometry.iter().enumerate() {
        if let Some(keys) = fluid_points(g, l0) {
            interrupt::check(
                made(&fluid_keys, &solid) + keys.len(),
                "building the geometry",
            )?;
            if keys.is_empty() {
                return Err((
                    format!("geometry[{gi}]"),
                    format!("this fluid shape contains no lattice point at l0 = {l0} m"),
                ));
            }
            for k in keys {
                if seen.insert(k) {
                    fluid_keys.push((k, gi));
                }
            }
        } else if let Some((mut pts, rot)) = solid_points(g, l0) {
            if let Some(r) = rot {
                rotate(&mut pts, r);
                rotation[gi] = Some(rotation_of(r));
                solid.extend(pts.into_iter().map(|(p, k)| (p, k, gi)));
            } else {
                for (n, (p, kind)) in pts.into_iter().enumerate() {
                    if n % CHECK_EVERY == 0 {
                        interrupt::check(n, "building the geometry")?;
                    }
                    let key = key_of(&p, l0);
                    match solid_at.get(&key) {
                        Some(&s) => {
                            if kind == Kind::Wall {
                                solid[s].1 = Kind::Wall;
                            }
                        }
                        None => {
                            solid_at.insert(key, solid.len());
                            solid.push((p, kind, gi));
                        }
                    }
                }
            }
        }
    }
    interrupt::check(made(&fluid_keys, &solid), "building the geometry")?;
    if fluid_keys.is_empty() {
        return Err((
            "geometry".into(),
            "the scenario has no fluid: add a box, sphere, ellipsoid, hemisphere or cap".into(),
        ));
    }
    // Fluid overlaps a solid when its cube meets a solid particle's cube: max-norm distance
    // below l0 in the solid's frame. Such a pair is closer than √3 l0 in any frame, so a
    // bucket grid of cell 2 l0 finds it among the 27 cells around the fluid particle.
    let cell = 2.0 * l0;
    let bucket = |p: &Vec3| [0, 1, 2].map(|a| (p[a] / cell).floor() as i64);
    let mut near: HashMap<Key, Vec<usize>> = HashMap::new();
    for (s, (p, _, _)) in solid.iter().enumerate() {
        if s % CHECK_EVERY == 0 {
            interrupt::check(s, "checking the geometry for overlaps")?;
        }
        near.entry(bucket(p)).or_default().push(s);
    }
    for (n, (k, gi)) in fluid_keys.iter().enumerate() {
        if n % CHECK_EVERY == 0 {
            interrupt::check(n + solid.len(), "checking the geometry for overlaps")?;
        }
        let p = at(*k, l0);
        let b = bucket(&p);
        for dk in -1..=1 {
            for dj in -1..=1 {
                for di in -1..=1 {
                    let nb = [b[0] + di, b[1] + dj, b[2] + dk];
                    for &s in near.get(&nb).map(|v| v.as_slice()).unwrap_or(&[]) {
                        let (sp, _, sg) = &solid[s];
                        if chebyshev(&p, sp, rotation[*sg].as_ref()) < OVERLAP * l0 {
                            return Err((
                                format!("geometry[{gi}]"),
                                format!(
                                    "fluid overlaps the solid of geometry[{sg}] at ({:.6}, {:.6}, {:.6}) m",
                                    p.x, p.y, p.z
                                ),
                            ));
                        }
                    }
                }
            }
        }
    }
    let fluid: Vec<Vec3> = fluid_keys.iter().map(|(k, _)| at(*k, l0)).collect();
    let velocity: Vec<Vec3> = sc.geometry.iter().map(|g| v3(&g.velocity())).collect();
    // A moving solid's automatic domain covers where it will be at the scenario's end time.
    let n = &sc.numerics;
    let end = n.end_time.unwrap_or(n.steps.unwrap_or(0) as f64 * n.dt);
    let moving: Vec<&(Vec3, Kind, usize)> = solid
        .iter()
        .filter(|s| velocity[s.2] != Vec3::zeros())
        .collect();
    let at_end = |(p, _, g): &(Vec3, Kind, usize)| p + velocity[*g] * end;
    let all = fluid
        .iter()
        .copied()
        .chain(solid.iter().map(|(p, _, _)| *p))
        .chain(moving.iter().map(|s| at_end(s)));
    let (mut lo, mut hi) = (Vec3::repeat(f64::MAX), Vec3::repeat(f64::MIN));
    for p in all {
        lo = lo.inf(&p);
        hi = hi.sup(&p);
    }
    let m = sc.domain.margin * l0;
    let domain_min = sc
        .domain
        .min
        .map(|a| v3(&a))
        .unwrap_or(lo - Vec3::repeat(m));
    let domain_max = sc
        .domain
        .max
        .map(|a| v3(&a))
        .unwrap_or(hi + Vec3::repeat(m));
    let outside = |p: &Vec3| (0..3).any(|a| p[a] < domain_min[a] || p[a] > domain_max[a]);
    if let Some(s) = moving.iter().find(|s| outside(&at_end(s))) {
        return Err((
            format!("geometry[{}].velocity", s.2),
            format!(
                "this moving solid leaves the domain by t = {end:e} s (its particle at {:?} m \
                 reaches {:?} m); enlarge [domain] or shorten the run",
                s.0.as_slice(),
                at_end(s).as_slice()
            ),
        ));
    }
    if (0..3).any(|a| lo[a] < domain_min[a] || hi[a] > domain_max[a]) {
        return Err((
            "domain".into(),
            format!(
                "the particles span {:?}..{:?} m, outside the domain",
                lo.as_slice(),
                hi.as_slice()
            ),
        ));
    }
    Ok(Built {
        fluid,
        solid_shape: solid.iter().map(|s| s.2).collect(),
        solid_velocity: if moving.is_empty() {
            Vec::new()
        } else {
            solid.iter().map(|s| velocity[s.2]).collect()
        },
        solid: solid.into_iter().map(|(p, k, _)| (p, k)).collect(),
        domain_min,
        domain_max,
    })
}
