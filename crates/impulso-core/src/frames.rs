//! Reference frames (docs/conventions.md, "Frames"). LVLH: z toward Earth's centre, y opposite the orbit
//! angular momentum, x = y × z (along the velocity on a circular orbit).

use nalgebra::{Matrix3, Vector3};

/// `C_lvlh←eci`: its rows are the LVLH axes written in ECI.
pub fn dcm_lvlh_from_eci(r_eci: &Vector3<f64>, v_eci: &Vector3<f64>) -> Matrix3<f64> {
    let z = -r_eci.normalize();
    let y = -r_eci.cross(v_eci).normalize();
    let x = y.cross(&z);
    Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
}

/// The frame that initial (and reported) Euler angles are taken relative to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reference {
    Lvlh,
    Eci,
}

/// `C_eci←b` of a body at 3-2-1 angles relative to `reference`, for the state (r, v).
pub fn dcm_eci_from_b(
    reference: Reference,
    r_eci: &Vector3<f64>,
    v_eci: &Vector3<f64>,
    yaw: f64,
    pitch: f64,
    roll: f64,
) -> Matrix3<f64> {
    let dcm_b_from_ref = crate::attitude::dcm_from_euler321(yaw, pitch, roll);
    match reference {
        Reference::Lvlh => dcm_lvlh_from_eci(r_eci, v_eci).transpose() * dcm_b_from_ref.transpose(),
        Reference::Eci => dcm_b_from_ref.transpose(),
    }
}
