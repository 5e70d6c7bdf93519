//! Contact angle from a side-view silhouette, as a goniometer measures it on a photograph.
//!
//! The baseline (plate top) is the bottom edge of the lowest liquid row. On each side of the
//! drop, the outermost liquid pixel edges of the rows between `skip` and `skip + band` above
//! the baseline are fitted with a circle (algebraic least squares); the contact point is
//! where that circle meets the baseline and the angle is the one between the baseline and
//! the circle's tangent there, measured inside the liquid: `θ = acos(−v_c / R)` for a
//! circle of radius `R` whose centre is `v_c` above the baseline. For a spherical cap the
//! fit is exact up to pixel quantisation.

use crate::mesh::MeshError;
use tiny_skia::Pixmap;

/// A binary silhouette: `true` where the liquid covers the pixel; row-major from the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Mask {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// One flag per pixel.
    pub data: Vec<bool>,
}

impl Mask {
    fn get(&self, x: u32, y: u32) -> bool {
        self.data[(y * self.width + x) as usize]
    }
}

/// Liquid pixels of a rendered picture: clearly blue ones (blue above red by a margin and
/// at least green), which excludes the grey plate, the neutral background and the labels.
pub fn liquid_mask(pm: &Pixmap) -> Mask {
    let data = pm
        .pixels()
        .iter()
        .map(|p| {
            let (r, g, b) = (p.red() as i32, p.green() as i32, p.blue() as i32);
            b >= 40 && b >= r + 30 && b >= g
        })
        .collect();
    Mask {
        width: pm.width(),
        height: pm.height(),
        data,
    }
}

/// Measurement settings in pixels / fractions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GonioParams {
    /// Rows closer than this to the baseline are ignored (the reconstructed surface rounds
    /// the contact-line corner over about one particle spacing).
    pub skip_px: f64,
    /// Height of the fitted band as a fraction of the drop height. The default, 1, fits
    /// each side's whole profile (the circle method of goniometers, exact for a spherical
    /// cap and robust to the lattice terraces of drops only ~10 spacings high); smaller
    /// values make the fit local to the contact line, for large gravity-flattened drops.
    pub band_frac: f64,
}

impl Default for GonioParams {
    fn default() -> Self {
        GonioParams {
            skip_px: 0.0,
            band_frac: 1.0,
        }
    }
}

/// One side of the drop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SideAngle {
    /// Contact point in pixel coordinates (x right, y down; on the baseline).
    pub contact: [f64; 2],
    /// Contact angle in degrees.
    pub angle_deg: f64,
    /// Silhouette points fitted.
    pub points: usize,
}

/// A goniometer reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Goniometry {
    /// Baseline row edge (pixel y of the plate top).
    pub baseline_y: f64,
    /// Left side.
    pub left: SideAngle,
    /// Right side.
    pub right: SideAngle,
    /// Mean of the two angles, degrees.
    pub mean_deg: f64,
}

/// Measure the contact angle on a rendered side-view picture ([`liquid_mask`] + [`measure`]).
pub fn measure_image(pm: &Pixmap, p: &GonioParams) -> Result<Goniometry, MeshError> {
    measure(&liquid_mask(pm), p)
}

/// Measure the contact angle of the drop silhouette in `mask`.
pub fn measure(mask: &Mask, p: &GonioParams) -> Result<Goniometry, MeshError> {
    let fail = |why: &str| MeshError::Input(format!("goniometer: {why}"));
    if mask.data.len() != (mask.width * mask.height) as usize {
        return Err(fail("mask size does not match its dimensions"));
    }
    let row_has = |y: u32| (0..mask.width).any(|x| mask.get(x, y));
    let bottom = (0..mask.height)
        .rev()
        .find(|&y| row_has(y))
        .ok_or_else(|| fail("no liquid in the picture"))?;
    let top = (0..mask.height).find(|&y| row_has(y)).unwrap_or(bottom);
    let baseline = bottom as f64 + 1.0;
    let drop_h = baseline - top as f64;
    let band = (p.band_frac * drop_h).max(6.0);
    let (mut left, mut right) = (Vec::new(), Vec::new());
    for y in top..=bottom {
        let v = baseline - (y as f64 + 0.5);
        if v < p.skip_px || v > p.skip_px + band {
            continue;
        }
        let first = (0..mask.width).find(|&x| mask.get(x, y));
        let last = (0..mask.width).rev().find(|&x| mask.get(x, y));
        if let (Some(a), Some(b)) = (first, last) {
            left.push([a as f64, v]);
            right.push([b as f64 + 1.0, v]);
        }
    }
    if left.len() < 5 {
        return Err(fail(&format!(
            "only {} silhouette rows between {:.1} and {:.1} px above the baseline",
            left.len(),
            p.skip_px,
            p.skip_px + band
        )));
    }
    let side = |pts: &[[f64; 2]], is_left: bool| -> Result<SideAngle, MeshError> {
        let (cu, cv, r) =
            fit_circle(pts).ok_or_else(|| fail("degenerate silhouette (no circle fit)"))?;
        if r <= cv.abs() {
            return Err(fail(
                "the fitted silhouette circle does not reach the baseline",
            ));
        }
        // Of the two baseline crossings, the one below the lowest fitted point.
        let half = (r * r - cv * cv).sqrt();
        let low = pts
            .iter()
            .min_by(|a, b| a[1].total_cmp(&b[1]))
            .map_or(cu, |p| p[0]);
        let u = [cu - half, cu + half]
            .into_iter()
            .min_by(|a, b| (a - low).abs().total_cmp(&(b - low).abs()))
            .unwrap_or(cu);
        // Tangent at the crossing, pointing up; the angle is measured from the baseline
        // direction that points into the drop (+u on the left, −u on the right).
        let (du, dv) = (u - cu, -cv);
        let (mut tu, mut tv) = (-dv, du);
        if tv < 0.0 {
            (tu, tv) = (-tu, -tv);
        }
        let into = if is_left { tu } else { -tu };
        Ok(SideAngle {
            contact: [u, baseline],
            angle_deg: tv.atan2(into).to_degrees(),
            points: pts.len(),
        })
    };
    let l = side(&left, true)?;
    let r = side(&right, false)?;
    Ok(Goniometry {
        baseline_y: baseline,
        left: l,
        right: r,
        mean_deg: 0.5 * (l.angle_deg + r.angle_deg),
    })
}

/// Algebraic (Kåsa) circle fit: centre (u, v) and radius; None if degenerate.
fn fit_circle(pts: &[[f64; 2]]) -> Option<(f64, f64, f64)> {
    let n = pts.len() as f64;
    let mu = pts.iter().map(|p| p[0]).sum::<f64>() / n;
    let mv = pts.iter().map(|p| p[1]).sum::<f64>() / n;
    // Solve for (a, b, c) in x² + y² = a x + b y + c, centred coordinates.
    let mut m = [[0.0f64; 3]; 3];
    let mut rhs = [0.0f64; 3];
    for p in pts {
        let (x, y) = (p[0] - mu, p[1] - mv);
        let row = [x, y, 1.0];
        let z = x * x + y * y;
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += row[i] * row[j];
            }
            rhs[i] += row[i] * z;
        }
    }
    let s = nalgebra::Matrix3::from_fn(|i, j| m[i][j]);
    let sol = s.lu().solve(&nalgebra::Vector3::from(rhs))?;
    let (cx, cy) = (0.5 * sol[0], 0.5 * sol[1]);
    let r2 = sol[2] + cx * cx + cy * cy;
    (r2 > 0.0 && r2.is_finite()).then(|| (cx + mu, cy + mv, r2.sqrt()))
}
