//! Spherical-cap geometry: the shape of a sessile drop of contact angle θ (docs/method.md
//! §13), shared by the geometry builder, the size budget, the measurement and the sweep.

/// Sphere radius of a spherical cap of volume `v` and contact angle `theta` [rad].
pub fn cap_radius(v: f64, theta: f64) -> f64 {
    let c = theta.cos();
    (3.0 * v / (std::f64::consts::PI * (2.0 - 3.0 * c + c * c * c))).cbrt()
}

/// Volume of a spherical cap of base radius `a` and contact angle `theta` [rad]:
/// `π a³ (2 − 3 cos θ + cos³ θ) / (3 sin³ θ)`.
pub fn cap_volume(a: f64, theta: f64) -> f64 {
    let (c, s) = (theta.cos(), theta.sin());
    std::f64::consts::PI * a.powi(3) * (2.0 - 3.0 * c + c * c * c) / (3.0 * s.powi(3))
}
