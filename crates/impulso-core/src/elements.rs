//! Osculating orbital elements from a state vector and back (docs/conventions.md, "Orbital elements"). Defined
//! everywhere: at e → 0 and i → 0 the undefined angles are set to 0 and the argument of
//! latitude / true longitude carry the position; e ≥ 1 is reported as parabolic or hyperbolic.

use nalgebra::Vector3;
use std::f64::consts::TAU;

use crate::error::{Error, Result};

/// Below this eccentricity the orbit is circular: argp is 0 and nu is the argument of latitude.
pub const CIRCULAR_E: f64 = 1e-11;
/// Below this sin(i) the orbit is equatorial: raan is 0 and angles run from +X.
pub const EQUATORIAL_SIN_I: f64 = 1e-11;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Conic {
    Elliptic,
    Parabolic,
    Hyperbolic,
}

impl Conic {
    pub fn name(self) -> &'static str {
        match self {
            Conic::Elliptic => "elliptic",
            Conic::Parabolic => "parabolic",
            Conic::Hyperbolic => "hyperbolic",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elements {
    /// Semi-major axis, m (negative for a hyperbola, infinite for a parabola).
    pub a: f64,
    pub e: f64,
    pub i: f64,
    pub raan: f64,
    pub argp: f64,
    pub nu: f64,
    /// Angle from the ascending node (from +X when equatorial) to the position.
    pub arg_latitude: f64,
    /// raan + argument of latitude, measured in the direction of motion.
    pub true_longitude: f64,
    /// Semi-latus rectum, m.
    pub p: f64,
    /// Specific orbital energy, J/kg.
    pub energy: f64,
    pub periapsis: f64,
    /// Infinite unless elliptic.
    pub apoapsis: f64,
    /// NaN unless elliptic.
    pub period: f64,
    pub conic: Conic,
    pub circular: bool,
    pub equatorial: bool,
}

fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    if a >= TAU {
        0.0
    } else {
        a
    }
}

/// Elements of the state `(r, v)` about a body of parameter `mu`.
pub fn from_state(mu: f64, r: &Vector3<f64>, v: &Vector3<f64>) -> Elements {
    let rn = r.norm();
    let h = r.cross(v);
    let hn = h.norm();
    let energy = 0.5 * v.norm_squared() - mu / rn;
    let e_vec = ((v.norm_squared() - mu / rn) * r - r.dot(v) * v) / mu;
    let e = e_vec.norm();
    let p = hn * hn / mu;
    let h_hat = h / hn;
    // Inclination from atan2: accurate at 0 and π where acos is not.
    let sin_i = (h_hat.x * h_hat.x + h_hat.y * h_hat.y).sqrt();
    let i = sin_i.atan2(h_hat.z);
    let equatorial = sin_i < EQUATORIAL_SIN_I;
    let node = if equatorial {
        Vector3::x()
    } else {
        Vector3::new(-h_hat.y, h_hat.x, 0.0) / sin_i
    };
    let raan = if equatorial {
        0.0
    } else {
        wrap(node.y.atan2(node.x))
    };
    // In-plane basis: node, then 90° ahead in the direction of motion.
    let q_axis = h_hat.cross(&node);
    let arg_latitude = wrap(r.dot(&q_axis).atan2(r.dot(&node)));
    let circular = e < CIRCULAR_E;
    let argp = if circular {
        0.0
    } else {
        wrap(e_vec.dot(&q_axis).atan2(e_vec.dot(&node)))
    };
    let nu = wrap(arg_latitude - argp);
    let true_longitude = wrap(raan + arg_latitude);
    let (a, conic) = if (e - 1.0).abs() < 1e-12 {
        (f64::INFINITY, Conic::Parabolic)
    } else if e < 1.0 {
        (-mu / (2.0 * energy), Conic::Elliptic)
    } else {
        (-mu / (2.0 * energy), Conic::Hyperbolic)
    };
    let periapsis = p / (1.0 + e);
    let (apoapsis, period) = match conic {
        Conic::Elliptic => (a * (1.0 + e), TAU * (a * a * a / mu).sqrt()),
        _ => (f64::INFINITY, f64::NAN),
    };
    Elements {
        a,
        e,
        i,
        raan,
        argp,
        nu,
        arg_latitude,
        true_longitude,
        p,
        energy,
        periapsis,
        apoapsis,
        period,
        conic,
        circular,
        equatorial,
    }
}

/// `(a, e, i)` of the state, as [`from_state`] gives them, without the angles in the plane: what
/// every output row carries (the full set is for the final state).
#[inline]
pub fn size_shape_tilt(mu: f64, r: &Vector3<f64>, v: &Vector3<f64>) -> (f64, f64, f64) {
    let rn = r.norm();
    let h = r.cross(v);
    let v2 = v.norm_squared();
    let e = (((v2 - mu / rn) * r - r.dot(v) * v) / mu).norm();
    let i = (h.x * h.x + h.y * h.y).sqrt().atan2(h.z);
    let a = if (e - 1.0).abs() < 1e-12 {
        f64::INFINITY
    } else {
        -mu / (2.0 * (0.5 * v2 - mu / rn))
    };
    (a, e, i)
}

/// State from classical elements (radians). `a` is negative for a hyperbola; parabolas are
/// not representable by `a` and are refused.
pub fn to_state(
    mu: f64,
    a: f64,
    e: f64,
    i: f64,
    raan: f64,
    argp: f64,
    nu: f64,
) -> Result<(Vector3<f64>, Vector3<f64>)> {
    if !(e >= 0.0) || !e.is_finite() {
        return Err(Error::invalid("e", "must be a finite number ≥ 0"));
    }
    if (e - 1.0).abs() < 1e-12 {
        return Err(Error::invalid(
            "e",
            "a parabola (e = 1) has no finite semi-major axis",
        ));
    }
    if (e < 1.0 && !(a > 0.0)) || (e > 1.0 && !(a < 0.0)) {
        return Err(Error::invalid(
            "a",
            "must be > 0 for e < 1 and < 0 for e > 1",
        ));
    }
    let p = a * (1.0 - e * e);
    let denom = 1.0 + e * nu.cos();
    if !(denom > 0.0) {
        return Err(Error::invalid(
            "nu",
            "is beyond the asymptote of the hyperbola",
        ));
    }
    let rn = p / denom;
    let (s_nu, c_nu) = nu.sin_cos();
    let r_pf = Vector3::new(rn * c_nu, rn * s_nu, 0.0);
    let k = (mu / p).sqrt();
    let v_pf = Vector3::new(-k * s_nu, k * (e + c_nu), 0.0);
    let rot = crate::attitude::r3(argp) * crate::attitude::r1(i) * crate::attitude::r3(raan);
    // rot is C_pf←eci; its transpose takes perifocal vectors to ECI.
    Ok((rot.transpose() * r_pf, rot.transpose() * v_pf))
}
