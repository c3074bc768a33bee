//! Drag and solar radiation pressure on flat plates and on the cannonball
//! (environment/surfaces.rs) against their closed forms: a face-on box is a cannonball of its
//! face, a plate at 45° takes the force of Montenbruck & Gill eq. 3.75 in direction and size, a
//! symmetric box has no torque about its centre and an offset panel r × F, drag never pushes along
//! the flow, and a mirror is pushed along its normal only.

use impulso_core::environment::surfaces::{
    box_facets, drag_cannonball, drag_facets, solar_pressure, srp_cannonball, srp_facets, Facet, AU,
};
use nalgebra::Vector3;

const RHO: f64 = 3e-12;
const P: f64 = 4.56e-6;

fn close(a: &Vector3<f64>, b: &Vector3<f64>, rel: f64) -> bool {
    (a - b).norm() <= rel * b.norm().max(1e-300)
}

#[test]
fn a_box_face_on_is_a_cannonball_of_its_face() {
    let facets = box_facets([0.1, 0.2, 0.3], 2.2, 0.0, 0.0);
    // the flow along +x meets only the +x face (0.2 × 0.3 m²)
    let v = Vector3::new(7600.0, 0.0, 0.0);
    let (f, t) = drag_facets(&facets, &v, RHO, &Vector3::zeros());
    assert!(
        close(&f, &drag_cannonball(0.06, 2.2, &v, RHO), 1e-15),
        "{f}"
    );
    assert_eq!(t, Vector3::zeros());
    // the Sun along +z lights only the +z face (0.1 × 0.2): absorbing, it is a cannonball of C_R = 1
    let (f, _) = srp_facets(&facets, &Vector3::z(), P, &Vector3::zeros());
    assert!(
        close(&f, &srp_cannonball(0.02, 1.0, &Vector3::z(), P), 1e-15),
        "{f}"
    );
    // and a face-on mirror is one of C_R = 2, a diffuser of 1 + 2/3 (eq. 3.75 at θ = 0)
    for (specular, diffuse, cr) in [
        (1.0, 0.0, 2.0),
        (0.0, 1.0, 1.0 + 2.0 / 3.0),
        (0.3, 0.5, 1.0 + 0.3 + 2.0 * 0.5 / 3.0),
    ] {
        let facets = box_facets([0.1, 0.2, 0.3], 2.2, specular, diffuse);
        let (f, _) = srp_facets(&facets, &Vector3::z(), P, &Vector3::zeros());
        assert!(
            close(&f, &srp_cannonball(0.02, cr, &Vector3::z(), P), 1e-15),
            "{specular} {diffuse}: {f}"
        );
    }
}

#[test]
fn a_plate_at_45_degrees_takes_the_closed_form() {
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let plate = Facet {
        area: 2.0,
        normal_b: Vector3::new(s, 0.0, s),
        centre_b: Vector3::zeros(),
        cd: 2.2,
        specular: 0.4,
        diffuse: 0.2,
    };
    // drag: the flow at 45° to the normal sees A cos 45°, the force along −v̂
    let v = Vector3::new(0.0, 0.0, 7000.0);
    let (f, _) = drag_facets(&[plate], &v, RHO, &Vector3::zeros());
    let expect = -0.5 * RHO * 7000.0 * 7000.0 * 2.2 * 2.0 * s;
    assert!(
        (f.z - expect).abs() < 1e-15 * expect.abs() && f.x == 0.0 && f.y == 0.0,
        "{f}"
    );
    // SRP with the Sun along +z: −P A cos θ [(1 − ρs) ŝ + 2 (ρs cos θ + ρd/3) n]
    let (f, _) = srp_facets(&[plate], &Vector3::z(), P, &Vector3::zeros());
    let along_n = 2.0 * (0.4 * s + 0.2 / 3.0);
    let expect = -P * 2.0 * s * (Vector3::new(0.0, 0.0, 1.0 - 0.4) + along_n * plate.normal_b);
    assert!(close(&f, &expect, 1e-15), "{f} {expect}");
    // its size and its angle from −ŝ, worked by hand: components (along n) and (along ŝ)
    let fx = P * 2.0 * s * along_n * s;
    let fz = P * 2.0 * s * (0.6 + along_n * s);
    assert!(((f.norm() - (fx * fx + fz * fz).sqrt()) / f.norm()).abs() < 1e-15);
    // the back of the plate is neither seen nor lit
    assert_eq!(
        drag_facets(&[plate], &(-v), RHO, &Vector3::zeros()).0,
        Vector3::zeros()
    );
    assert_eq!(
        srp_facets(&[plate], &(-Vector3::z()), P, &Vector3::zeros()).0,
        Vector3::zeros()
    );
}

#[test]
fn a_symmetric_box_has_no_torque_about_its_centre_and_an_offset_panel_has_r_cross_f() {
    let facets = box_facets([0.3, 0.2, 0.1], 2.2, 0.2, 0.3);
    let dirs = [
        Vector3::new(1.0, 2.0, 3.0).normalize(),
        Vector3::new(-0.3, 0.1, 0.9).normalize(),
        Vector3::new(0.0, -1.0, 0.0),
    ];
    for d in dirs {
        let (f, t) = drag_facets(&facets, &(d * 7500.0), RHO, &Vector3::zeros());
        assert!(t.norm() <= 1e-15 * f.norm() * 0.3, "{t}");
        let (f, t) = srp_facets(&facets, &d, P, &Vector3::zeros());
        assert!(t.norm() <= 1e-15 * f.norm() * 0.3, "{t}");
        // about another point c the torque is (−c) × F
        let c = Vector3::new(0.01, -0.02, 0.05);
        let (f2, t2) = srp_facets(&facets, &d, P, &c);
        assert!(f2 == f && close(&t2, &(-c).cross(&f), 1e-12));
    }
    // a panel 1 m out along +y, facing +x: its whole force acts at its centre
    let panel = Facet {
        area: 0.5,
        normal_b: Vector3::x(),
        centre_b: Vector3::new(0.0, 1.0, 0.0),
        cd: 2.2,
        specular: 0.1,
        diffuse: 0.1,
    };
    let com = Vector3::new(0.0, 0.1, 0.0);
    let sun = Vector3::new(1.0, 0.0, 1.0).normalize();
    let (f, t) = srp_facets(&[panel], &sun, P, &com);
    assert!(close(&t, &(panel.centre_b - com).cross(&f), 1e-15) && t.norm() > 0.0);
    let (f, t) = drag_facets(&[panel], &(sun * 7000.0), RHO, &com);
    assert!(close(&t, &(panel.centre_b - com).cross(&f), 1e-15) && t.norm() > 0.0);
}

#[test]
fn drag_never_pushes_along_the_flow_and_a_mirror_is_pushed_along_its_normal() {
    let facets = box_facets([0.1, 0.1, 0.34], 2.2, 0.5, 0.2);
    for k in 0..500 {
        let (a, b) = (k as f64 * 0.37, k as f64 * 0.11);
        let v = Vector3::new(a.cos() * b.cos(), a.sin() * b.cos(), b.sin()) * 7600.0;
        let (f, _) = drag_facets(&facets, &v, RHO, &Vector3::zeros());
        // flat plates: the force is exactly along −v (the power F·v is −|F||v|, never positive)
        assert!(
            f.dot(&v) < 0.0 && f.cross(&v).norm() < 1e-12 * f.norm() * v.norm(),
            "{f}"
        );
        // the swept area Σ A_i |n_i·v̂| of a box is between its smallest face and the norm of (A_x, A_y, A_z)
        let area = -f.dot(&v) / v.norm() / (0.5 * RHO * v.norm_squared() * 2.2);
        let most = (0.01f64.powi(2) + 2.0 * 0.034f64.powi(2)).sqrt();
        assert!(
            (0.01 * (1.0 - 1e-12)..=most * (1.0 + 1e-12)).contains(&area),
            "{area}"
        );
        // sunlight on the box pushes away from the Sun, never towards it
        let (f, _) = srp_facets(&facets, &(v / 7600.0), P, &Vector3::zeros());
        assert!(f.dot(&v) < 0.0);
    }
    let mirror = Facet {
        area: 1.0,
        normal_b: Vector3::z(),
        centre_b: Vector3::zeros(),
        cd: 2.2,
        specular: 1.0,
        diffuse: 0.0,
    };
    for theta in [0.0f64, 0.3, 0.8, 1.3] {
        let sun = Vector3::new(theta.sin(), 0.0, theta.cos());
        let (f, _) = srp_facets(&[mirror], &sun, P, &Vector3::zeros());
        // −2 P A cos²θ n
        assert!(
            close(&f, &(-2.0 * P * theta.cos().powi(2) * Vector3::z()), 1e-15),
            "{theta}: {f}"
        );
    }
    assert!((solar_pressure(AU * 1.0167) / P - 1.0 / 1.0167f64.powi(2)).abs() < 1e-15);
    assert_eq!(
        drag_facets(&facets, &Vector3::zeros(), RHO, &Vector3::zeros()).0,
        Vector3::zeros()
    );
}
