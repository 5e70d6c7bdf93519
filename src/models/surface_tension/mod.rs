//! Surface-tension models (docs/method.md §5, §7): `adhesion` (Kondo's potential
//! with coefficients from the works of cohesion and adhesion), the inter-particle potential of
//! Kondo et al. (2007) and its lattice constants, the surface-tension free-surface detection and wetting
//! classification, the Ishii–Sugii (2012) force, the proposed `natsume` wetting model, and a static
//! virtual-work test of which contact angle a model's forces hold a drop at.

pub mod adhesion;
pub mod classify;
pub mod ishii_sugii2012;
pub mod kondo2007;
pub mod natsume2022;
pub mod virtual_work;
