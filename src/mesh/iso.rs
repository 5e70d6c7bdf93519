//! The iso value that puts the reconstructed surface of a flat lattice body on the faces of
//! its particles' cubes.
//!
//! splashsurf's level-set field is `φ(x) = Σ_j V_j W(|x − x_j|)` with the particle volume
//! `V_j = m / ρ_j` and the SPH density `ρ_j = m Σ_k W(|x_j − x_k|)`, so `φ` does not depend on
//! the particle radius or mass. Particles of the outermost layer have fewer neighbours, a
//! lower `ρ_j` and a larger `V_j`, which lifts `φ` near the surface: at the true edge of the
//! body (half a spacing outside the last layer) `φ` is not 1/2 but about 0.59 for a compact
//! support of 2 l0. [`boundary_iso`] evaluates `φ` there for a half-space of the cubic
//! lattice, averaged over the face, and is the default iso value.

/// splashsurf's cubic spline with compact support `h` at distance `r`.
fn cubic(r: f64, h: f64) -> f64 {
    let q = 2.0 * r / h;
    let s = 8.0 / (h * h * h);
    let pi = std::f64::consts::PI;
    if q < 1.0 {
        s * 3.0 / (2.0 * pi) * (2.0 / 3.0 - q * q + 0.5 * q * q * q)
    } else if q < 2.0 {
        s * (2.0 - q).powi(3) / (4.0 * pi)
    } else {
        0.0
    }
}

/// φ at the face of a flat lattice half-space (layers at z = 0, −l0, −2 l0, …; face at
/// z = l0/2), averaged over a 4 × 4 grid of points on one lattice cell of the face, for a
/// compact support of `h_over_l0` spacings.
pub fn boundary_iso(h_over_l0: f64) -> f64 {
    let h = h_over_l0;
    let reach = h.ceil() as i64 + 1;
    // Shepard denominators Σ_k W of the layers at depth d (d > reach: bulk).
    let density = |d: i64| -> f64 {
        let mut s = 0.0;
        for k in -reach..=reach {
            if k > d {
                continue; // above the top layer
            }
            for j in -reach..=reach {
                for i in -reach..=reach {
                    s += cubic(((i * i + j * j + k * k) as f64).sqrt(), h);
                }
            }
        }
        s
    };
    let rho: Vec<f64> = (0..=reach + 1).map(density).collect();
    let n = 4;
    let mut total = 0.0;
    for a in 0..n {
        for b in 0..n {
            let (x, y) = ((a as f64 + 0.5) / n as f64, (b as f64 + 0.5) / n as f64);
            for (d, rho_d) in rho.iter().enumerate() {
                for j in -reach..=reach {
                    for i in -reach..=reach {
                        let dz = 0.5 + d as f64;
                        let r = ((x - i as f64).powi(2) + (y - j as f64).powi(2) + dz * dz).sqrt();
                        total += cubic(r, h) / rho_d;
                    }
                }
            }
        }
    }
    total / (n * n) as f64
}
