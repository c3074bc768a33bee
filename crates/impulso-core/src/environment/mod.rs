//! The Earth the vehicle moves about (docs/models.md, "Time and Earth orientation"): its
//! orientation in space and its ellipsoid. The further environment models (gravity field,
//! atmosphere, radiation pressure, third bodies, magnetic field) take their place beside these.

pub mod atmosphere;
pub mod earth_orientation;
pub mod facet_set;
pub mod geodetic;
pub mod gravity_field;
pub mod lagrange;
pub mod legendre;
pub mod magnetic;
pub mod moon;
pub mod perturbations;
pub mod shadow;
pub mod slow_terms;
pub mod space_weather;
pub mod sun;
pub mod surfaces;
pub mod third_body;
