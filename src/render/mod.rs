//! Pictures of a run: the reconstructed liquid surface (blue, Blinn–Phong shaded) on the
//! solid (grey), over a neutral background, with a scale bar in millimetres, the time, and on
//! the side view the contact angle drawn like a goniometer picture (tangents at the two
//! contact points and the angle).
//!
//! Everything is drawn by nureru's own orthographic z-buffer rasteriser ([`raster`]) at
//! twice the output resolution and box-filtered down (anti-aliasing); tiny-skia draws the
//! overlay lines and encodes the PNG; labels use a built-in bitmap font ([`font`]).

pub mod font;
pub mod goniometer;
pub mod raster;
mod run;

pub use run::{render_gif, render_run};

use crate::mesh::{Mesh, MeshError};
use goniometer::{GonioParams, Goniometry};
use raster::{Camera, Canvas, Material, ShadowMap};
use tiny_skia::{Color, LineCap, Paint, PathBuilder, Pixmap, Stroke, Transform};

/// Viewing direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// Looking along +y: x to the right, z up (the goniometer view).
    Side,
    /// From the front left, 30° above the plate.
    Oblique,
    /// Looking down −z: x to the right, y up.
    Top,
}

impl View {
    /// Every view.
    pub const ALL: [View; 3] = [View::Side, View::Oblique, View::Top];

    /// Lower-case name used in file names.
    pub fn name(self) -> &'static str {
        match self {
            View::Side => "side",
            View::Oblique => "oblique",
            View::Top => "top",
        }
    }

    fn camera(self) -> Camera {
        match self {
            View::Side => Camera::looking([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
            View::Oblique => {
                let (az, el) = (35f64.to_radians(), 30f64.to_radians());
                // Camera in front (−y), to the left (−x) and above the drop.
                let f = [az.sin() * el.cos(), az.cos() * el.cos(), -el.sin()];
                Camera::looking(f, [0.0, 0.0, 1.0])
            }
            View::Top => Camera::looking([0.0, 0.0, -1.0], [0.0, 1.0, 0.0]),
        }
    }
}

/// What to draw: world geometry in metres.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    /// Liquid surface.
    pub liquid: Mesh,
    /// Solid bodies (plate boxes or particle cubes).
    pub solid: Mesh,
    /// Box to frame (fits in the picture); the liquid's bounds with a margin if None.
    pub frame: Option<([f64; 3], [f64; 3])>,
    /// Simulated time to print, seconds.
    pub time: Option<f64>,
    /// Silhouette rows closer than this to the plate (metres) are left out of the
    /// goniometer fit (the reconstructed contact-line corner is rounded).
    pub gonio_skip: f64,
}

/// Picture settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    /// Viewing direction.
    pub view: View,
    /// Picture width in pixels.
    pub width: u32,
    /// Picture height in pixels.
    pub height: u32,
    /// Draw the scale bar, time and (side view) the contact angle.
    pub annotate: bool,
    /// Angle to print on the side view instead of the one measured from the silhouette,
    /// with the name of its method.
    pub angle: Option<(f64, &'static str)>,
}

/// A rendered picture and, for an annotated side view, the goniometer reading.
pub struct Picture {
    /// The image (opaque RGBA).
    pub pixmap: Pixmap,
    /// Goniometer reading of the side view's silhouette, when one could be made.
    pub gonio: Option<Goniometry>,
}

const LIQUID: Material = Material {
    color: [0.16, 0.42, 0.86],
    ambient: 0.28,
    specular: 0.45,
    shininess: 60.0,
};
const SOLID: Material = Material {
    color: [0.62, 0.62, 0.64],
    ambient: 0.45,
    specular: 0.05,
    shininess: 8.0,
};

/// Render `scene`. Sizes must be 16 to 8192 pixels.
pub fn render(scene: &Scene, opt: &RenderOptions) -> Result<Picture, MeshError> {
    let ok = |s: u32| (16..=8192).contains(&s);
    if !ok(opt.width) || !ok(opt.height) {
        return Err(MeshError::Input(format!(
            "picture size {}x{} must be 16 to 8192 pixels each way",
            opt.width, opt.height
        )));
    }
    let (lo, hi) = match scene.frame.or_else(|| scene.liquid.bounds()) {
        Some(b) => b,
        None => {
            return Err(MeshError::Input(
                "nothing to render: empty liquid mesh".into(),
            ));
        }
    };
    const SS: u32 = 2;
    let mut cam = opt.view.camera();
    cam.frame_box(lo, hi, (opt.width * SS, opt.height * SS), 0.9);
    // Light from the left, 40° to 50° above the plate and a little in front of the picture
    // plane: the drop's front is lit and its shadow falls to the right, where it shows.
    let l: [f64; 3] = std::array::from_fn(|a| {
        -0.7 * cam.right[a] + 0.6 * [0.0, 0.0, 1.0][a] - 0.2 * cam.forward[a]
    });
    let mut canvas = Canvas::new(
        cam.size.0,
        cam.size.1,
        [0.97, 0.97, 0.96],
        [0.86, 0.86, 0.85],
    );
    // The liquid casts a shadow on the solid (not on itself: the drop stays evenly shaded).
    let shadow = ShadowMap::new(&scene.liquid, l, lo, hi, 1024);
    canvas.draw_mesh(&cam, &scene.solid, &SOLID, l, 2, Some(&shadow));
    canvas.draw_mesh(&cam, &scene.liquid, &LIQUID, l, 1, None);
    let small = canvas.downsample(SS);
    let mut pm = Pixmap::new(small.width, small.height)
        .ok_or_else(|| MeshError::Input("cannot allocate the picture".into()))?;
    for (px, c) in pm.pixels_mut().iter_mut().zip(&small.color) {
        let [r, g, b] = c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8);
        *px = tiny_skia::ColorU8::from_rgba(r, g, b, 255).premultiply();
    }
    let px_per_m = cam.scale / SS as f64;
    let mut gonio = None;
    if opt.view == View::Side {
        let mask = goniometer::liquid_mask(&pm);
        let params = GonioParams {
            skip_px: scene.gonio_skip * px_per_m,
            ..GonioParams::default()
        };
        gonio = goniometer::measure(&mask, &params).ok();
    }
    if opt.annotate {
        annotate(&mut pm, scene, opt, px_per_m, gonio.as_ref());
    }
    Ok(Picture { pixmap: pm, gonio })
}

fn stroke_line(pm: &mut Pixmap, a: [f64; 2], b: [f64; 2], width: f32, color: Color) {
    let mut pb = PathBuilder::new();
    pb.move_to(a[0] as f32, a[1] as f32);
    pb.line_to(b[0] as f32, b[1] as f32);
    if let Some(path) = pb.finish() {
        let mut paint = Paint::default();
        paint.set_color(color);
        paint.anti_alias = true;
        let stroke = Stroke {
            width,
            line_cap: LineCap::Round,
            ..Stroke::default()
        };
        pm.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    }
}

/// A 1-2-5 length in millimetres close to `target_mm` from below.
fn nice_mm(target_mm: f64) -> f64 {
    let e = target_mm.log10().floor();
    let base = 10f64.powf(e);
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * base)
        .find(|&v| v <= target_mm)
        .unwrap_or(base)
}

fn format_mm(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    format!("{s} mm")
}

fn annotate(
    pm: &mut Pixmap,
    scene: &Scene,
    opt: &RenderOptions,
    px_per_m: f64,
    g: Option<&Goniometry>,
) {
    let (w, h) = (pm.width() as f32, pm.height() as f32);
    let ts = (h / 160.0).round().max(2.0);
    let black = Color::from_rgba8(20, 20, 20, 255);
    // Scale bar, bottom left.
    let mm = nice_mm(0.25 * w as f64 / px_per_m * 1e3);
    let len = mm * 1e-3 * px_per_m;
    let (x0, y0) = (0.05 * w as f64, h as f64 - 3.0 * ts as f64);
    let label = format_mm(mm);
    font::draw_label(pm, &label, x0 as f32, y0 as f32 - 10.0 * ts, ts, black);
    stroke_line(pm, [x0, y0], [x0 + len, y0], ts, black);
    if let Some(t) = scene.time {
        font::draw_label(
            pm,
            &format!("t = {:.2} ms", t * 1e3),
            0.04 * w,
            0.04 * h,
            ts,
            black,
        );
    }
    if opt.view != View::Side {
        return;
    }
    let Some(g) = g else { return };
    let red = Color::from_rgba8(220, 40, 30, 255);
    let span = g.right.contact[0] - g.left.contact[0];
    let tl = (0.35 * span).max(20.0);
    stroke_line(
        pm,
        [g.left.contact[0] - 0.15 * span, g.baseline_y],
        [g.right.contact[0] + 0.15 * span, g.baseline_y],
        0.5 * ts,
        Color::from_rgba8(40, 40, 40, 255),
    );
    for (s, dir) in [(&g.left, 1.0), (&g.right, -1.0)] {
        let a = s.angle_deg.to_radians();
        let end = [
            s.contact[0] + dir * tl * a.cos(),
            s.contact[1] - tl * a.sin(),
        ];
        stroke_line(pm, s.contact, end, 0.6 * ts, red);
    }
    let text = match opt.angle {
        Some((v, method)) => format!("θ = {v:.1}° ({method}), silhouette {:.1}°", g.mean_deg),
        None => format!(
            "θ = {:.1}° (L {:.1}°, R {:.1}°)",
            g.mean_deg, g.left.angle_deg, g.right.angle_deg
        ),
    };
    // Shrink the dots of a label too long for the picture (at least 1 pixel).
    let fit = (0.92 * w / (6.0 * text.chars().count() as f32))
        .floor()
        .max(1.0);
    let ls = ts.min(fit);
    let tx = (w - font::text_width(&text, ls)) / 2.0;
    font::draw_label(pm, &text, tx.max(2.0), 0.04 * h + 12.0 * ts, ls, red);
}
