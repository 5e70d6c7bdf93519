//! Orthographic z-buffer triangle rasteriser with Blinn–Phong shading.

use crate::mesh::{Mesh, cross, dot, norm, sub};

/// An orthographic camera: world point `p` maps to pixel
/// `(cx + s (p·right − o_r), cy − s (p·up − o_u))` with depth `p·forward`.
#[derive(Debug, Clone, Copy)]
pub struct Camera {
    /// Image-right direction in the world (unit).
    pub right: [f64; 3],
    /// Image-up direction in the world (unit).
    pub up: [f64; 3],
    /// Viewing direction, into the screen (unit).
    pub forward: [f64; 3],
    /// World point at the image centre.
    pub center: [f64; 3],
    /// Pixels per metre.
    pub scale: f64,
    /// Image width and height in pixels.
    pub size: (u32, u32),
}

impl Camera {
    /// A camera looking along `forward` (`up_hint` fixes the roll).
    pub fn looking(forward: [f64; 3], up_hint: [f64; 3]) -> Self {
        let f = unit(forward);
        let right = unit(cross(f, up_hint));
        let up = cross(right, f);
        Camera {
            right,
            up,
            forward: f,
            center: [0.0; 3],
            scale: 1.0,
            size: (1, 1),
        }
    }

    /// Pixel coordinates (x right, y down) and depth of a world point.
    pub fn project(&self, p: [f64; 3]) -> [f64; 3] {
        let d = sub(p, self.center);
        [
            0.5 * self.size.0 as f64 + self.scale * dot(d, self.right),
            0.5 * self.size.1 as f64 - self.scale * dot(d, self.up),
            dot(d, self.forward),
        ]
    }

    /// Scale and centre so that the box `lo..hi` fills at most `fill` of the image.
    pub fn frame_box(&mut self, lo: [f64; 3], hi: [f64; 3], size: (u32, u32), fill: f64) {
        self.size = size;
        self.center = std::array::from_fn(|a| 0.5 * (lo[a] + hi[a]));
        let (mut wr, mut wu) = (0.0f64, 0.0f64);
        for i in 0..8 {
            let c = [0, 1, 2].map(|a| if i >> a & 1 == 1 { hi[a] } else { lo[a] });
            let d = sub(c, self.center);
            wr = wr.max(dot(d, self.right).abs());
            wu = wu.max(dot(d, self.up).abs());
        }
        let sx = fill * size.0 as f64 / (2.0 * wr.max(1e-30));
        let sy = fill * size.1 as f64 / (2.0 * wu.max(1e-30));
        self.scale = sx.min(sy);
    }
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let l = norm(v);
    if l > 0.0 {
        v.map(|x| x / l)
    } else {
        [0.0, 0.0, 1.0]
    }
}

/// Surface appearance.
#[derive(Debug, Clone, Copy)]
pub struct Material {
    /// Linear RGB base colour in 0..1.
    pub color: [f32; 3],
    /// Ambient fraction.
    pub ambient: f32,
    /// Specular strength (white highlight).
    pub specular: f32,
    /// Blinn–Phong exponent.
    pub shininess: f32,
}

/// Colour and depth buffers; `object` records which draw call covers each pixel (0 = none).
pub struct Canvas {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGB per pixel, row-major from the top.
    pub color: Vec<[f32; 3]>,
    depth: Vec<f64>,
    /// Object id per pixel.
    pub object: Vec<u8>,
}

impl Canvas {
    /// A canvas filled with a vertical gradient from `top` to `bottom`.
    pub fn new(width: u32, height: u32, top: [f32; 3], bottom: [f32; 3]) -> Self {
        let n = (width * height) as usize;
        let mut color = Vec::with_capacity(n);
        for y in 0..height {
            let t = y as f32 / (height.max(2) - 1) as f32;
            let c = std::array::from_fn(|k| top[k] + t * (bottom[k] - top[k]));
            color.extend(std::iter::repeat_n(c, width as usize));
        }
        Canvas {
            width,
            height,
            color,
            depth: vec![f64::INFINITY; n],
            object: vec![0; n],
        }
    }

    /// Rasterise `mesh` with smooth (interpolated vertex normal) two-sided shading.
    /// `light` points towards the light.
    pub fn draw_mesh(
        &mut self,
        cam: &Camera,
        mesh: &Mesh,
        mat: &Material,
        light: [f64; 3],
        id: u8,
        shadow: Option<&ShadowMap>,
    ) {
        let normals = mesh.vertex_normals();
        let scr: Vec<[f64; 3]> = mesh.vertices.iter().map(|&p| cam.project(p)).collect();
        let l = unit(light);
        let v = cam.forward.map(|x| -x);
        let h = unit([l[0] + v[0], l[1] + v[1], l[2] + v[2]]);
        for t in &mesh.triangles {
            let [a, b, c] = t.map(|i| scr[i]);
            let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            if area.abs() < 1e-12 {
                continue;
            }
            let x0 = a[0].min(b[0]).min(c[0]).floor().max(0.0) as i64;
            let x1 = a[0].max(b[0]).max(c[0]).ceil().min(self.width as f64 - 1.0) as i64;
            let y0 = a[1].min(b[1]).min(c[1]).floor().max(0.0) as i64;
            let y1 = a[1]
                .max(b[1])
                .max(c[1])
                .ceil()
                .min(self.height as f64 - 1.0) as i64;
            let [na, nb, nc] = t.map(|i| normals[i]);
            let [pa, pb, pc] = t.map(|i| mesh.vertices[i]);
            for y in y0..=y1 {
                let py = y as f64 + 0.5;
                for x in x0..=x1 {
                    let px = x as f64 + 0.5;
                    // Barycentric weights from edge functions (pixel centre sampling).
                    let wa = ((b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px)) / area;
                    let wb = ((c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px)) / area;
                    let wc = 1.0 - wa - wb;
                    if wa < 0.0 || wb < 0.0 || wc < 0.0 {
                        continue;
                    }
                    let z = wa * a[2] + wb * b[2] + wc * c[2];
                    let k = (y as u32 * self.width + x as u32) as usize;
                    if z >= self.depth[k] {
                        continue;
                    }
                    self.depth[k] = z;
                    self.object[k] = id;
                    let mut n = unit(std::array::from_fn(|i| {
                        wa * na[i] + wb * nb[i] + wc * nc[i]
                    }));
                    if dot(n, v) < 0.0 {
                        n = n.map(|x| -x);
                    }
                    let in_shadow = shadow.is_some_and(|sm| {
                        sm.occluded(std::array::from_fn(|i| {
                            wa * pa[i] + wb * pb[i] + wc * pc[i]
                        }))
                    });
                    let (mut diffuse, mut spec) = (0.0, 0.0);
                    if !in_shadow {
                        diffuse = dot(n, l).max(0.0) as f32;
                        spec = (dot(n, h).max(0.0) as f32).powf(mat.shininess) * mat.specular;
                    }
                    let lit = mat.ambient + (1.0 - mat.ambient) * diffuse;
                    self.color[k] = mat.color.map(|c| (c * lit + spec).min(1.0));
                }
            }
        }
    }

    /// Box-filter downsampling by an integer factor.
    pub fn downsample(&self, f: u32) -> Canvas {
        let (w, h) = (self.width / f, self.height / f);
        let mut out = Canvas::new(w, h, [0.0; 3], [0.0; 3]);
        let inv = 1.0 / (f * f) as f32;
        for y in 0..h {
            for x in 0..w {
                let mut s = [0.0f32; 3];
                let mut votes = [0u32; 256];
                for dy in 0..f {
                    for dx in 0..f {
                        let k = ((y * f + dy) * self.width + x * f + dx) as usize;
                        for (c, v) in s.iter_mut().zip(self.color[k]) {
                            *c += v;
                        }
                        votes[self.object[k] as usize] += 1;
                    }
                }
                let k = (y * w + x) as usize;
                out.color[k] = s.map(|c| c * inv);
                // Majority object; ties go to the lower id (background first).
                out.object[k] = (0..256).max_by_key(|&i| (votes[i], 255 - i)).unwrap_or(0) as u8;
            }
        }
        out
    }
}

/// Depth of the shadow-casting geometry as seen from the light (a shadow map).
pub struct ShadowMap {
    cam: Camera,
    depth: Vec<f64>,
    bias: f64,
}

impl ShadowMap {
    /// Render `caster` from the direction `light` (towards the light) over the box `lo..hi`
    /// at `res × res` texels.
    pub fn new(caster: &Mesh, light: [f64; 3], lo: [f64; 3], hi: [f64; 3], res: u32) -> Self {
        let l = unit(light);
        let hint = if l[2].abs() > 0.9 {
            [0.0, 1.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        };
        let mut cam = Camera::looking(l.map(|x| -x), hint);
        cam.frame_box(lo, hi, (res, res), 1.0);
        let mut c = Canvas::new(res, res, [0.0; 3], [0.0; 3]);
        let mat = Material {
            color: [0.0; 3],
            ambient: 1.0,
            specular: 0.0,
            shininess: 1.0,
        };
        c.draw_mesh(&cam, caster, &mat, light, 1, None);
        // Two texels of slack against self-shadowing ("acne").
        let bias = 2.0 / cam.scale;
        ShadowMap {
            cam,
            depth: c.depth,
            bias,
        }
    }

    /// Whether the world point `p` lies behind the caster as seen from the light.
    pub fn occluded(&self, p: [f64; 3]) -> bool {
        let q = self.cam.project(p);
        let (w, h) = self.cam.size;
        if q[0] < 0.0 || q[1] < 0.0 || q[0] >= w as f64 || q[1] >= h as f64 {
            return false;
        }
        let k = (q[1] as u32 * w + q[0] as u32) as usize;
        self.depth[k] < q[2] - self.bias
    }
}

/// An axis-aligned box as an outward-wound triangle mesh with separate vertices per face
/// (so that the vertex normals give flat faces; the mesh is not edge-connected).
pub fn box_mesh(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
    let corner = |i: usize| [0, 1, 2].map(|a| if i >> a & 1 == 1 { hi[a] } else { lo[a] });
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let mut mesh = Mesh::default();
    for q in quads {
        let b = mesh.vertices.len();
        mesh.vertices.extend(q.map(corner));
        mesh.triangles.push([b, b + 1, b + 2]);
        mesh.triangles.push([b, b + 2, b + 3]);
    }
    mesh
}
