//! Surface-tension models (METHOD §5, §7). This version has the inter-particle potential of
//! Kondo et al. (2007) and its lattice constants; the forces and the wetting models follow.

pub mod kondo2007;
