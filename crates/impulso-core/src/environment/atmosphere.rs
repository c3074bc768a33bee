//! Density of the upper atmosphere, kg/m³, for drag: three models of increasing fidelity and
//! cost. Each is a pure function of where and when (and, for NRLMSISE-00, of the solar and
//! geomagnetic activity, `space_weather`); the caller supplies the geodetic height it already has.

pub mod exponential;
pub mod harris_priester;
pub mod nrlmsise;
