//! The facets of one run laid out for the right-hand side: the same drag and radiation forces and
//! torques as `surfaces::drag_facets` and `surfaces::srp_facets` (their definitions), regrouped so
//! that a step costs a few multiply-adds per facet and no branch.
//!
//! Every facet's force is a scalar weight times a vector shared by all (drag: v̂; radiation: ŝ)
//! plus, for radiation, a scalar times the facet's own normal. So the sums over facets are of
//! scalars and of fixed vectors scaled by them:
//! - drag: with wᵢ = C_Dᵢ Aᵢ max(nᵢ·v̂, 0), F = −q (Σwᵢ) v̂ and τ = −q (Σ wᵢ armᵢ) × v̂;
//! - radiation: with aᵢ = Aᵢ cᵢ (1 − ρsᵢ) and bᵢ = 2 Aᵢ cᵢ (ρsᵢ cᵢ + ρdᵢ/3), cᵢ = max(nᵢ·ŝ, 0),
//!   F = −P [(Σaᵢ) ŝ + Σ bᵢ nᵢ] and τ = −P [(Σ aᵢ armᵢ) × ŝ + Σ bᵢ (armᵢ × nᵢ)];
//!
//! armᵢ the facet's centre less the centre of mass, and armᵢ × nᵢ taken once per run.

use nalgebra::Vector3;

use crate::environment::surfaces::Facet;

/// The facets' constants, one entry per facet.
#[derive(Debug, Clone, Default)]
pub struct FacetSet {
    normal_b: Vec<Vector3<f64>>,
    arm_b: Vec<Vector3<f64>>,
    arm_cross_normal_b: Vec<Vector3<f64>>,
    cd_area: Vec<f64>,
    area: Vec<f64>,
    specular: Vec<f64>,
    diffuse_third: Vec<f64>,
}

impl FacetSet {
    /// The facets with their arms about `com_b`.
    pub fn new(facets: &[Facet], com_b: &Vector3<f64>) -> Self {
        let mut set = FacetSet::default();
        for f in facets {
            let arm = f.centre_b - com_b;
            set.normal_b.push(f.normal_b);
            set.arm_b.push(arm);
            set.arm_cross_normal_b.push(arm.cross(&f.normal_b));
            set.cd_area.push(f.cd * f.area);
            set.area.push(f.area);
            set.specular.push(f.specular);
            set.diffuse_third.push(f.diffuse / 3.0);
        }
        set
    }

    /// Drag force and torque, body axes, N and N·m: `surfaces::drag_facets`.
    #[inline(always)]
    pub fn drag(&self, v_rel_b: &Vector3<f64>, rho: f64) -> (Vector3<f64>, Vector3<f64>) {
        let speed2 = v_rel_b.norm_squared();
        if speed2 == 0.0 {
            return (Vector3::zeros(), Vector3::zeros());
        }
        let speed = speed2.sqrt();
        let v_hat = v_rel_b / speed;
        let (mut sum, mut moment) = (0.0, Vector3::zeros());
        for k in 0..self.normal_b.len() {
            let w = self.cd_area[k] * self.normal_b[k].dot(&v_hat).max(0.0);
            sum += w;
            moment += self.arm_b[k] * w;
        }
        let q = -0.5 * rho * speed2;
        (v_hat * (q * sum), moment.cross(&v_hat) * q)
    }

    /// Radiation force and torque, body axes: `surfaces::srp_facets`, `sun_b` the unit vector
    /// to the Sun and `pressure` the pressure there times the lit fraction, N/m².
    #[inline(always)]
    pub fn srp(&self, sun_b: &Vector3<f64>, pressure: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (mut sum_a, mut arm_a) = (0.0, Vector3::zeros());
        let (mut normal_b_sum, mut arm_normal_b) = (Vector3::zeros(), Vector3::zeros());
        for k in 0..self.normal_b.len() {
            let c = self.normal_b[k].dot(sun_b).max(0.0);
            let ac = self.area[k] * c;
            let a = ac * (1.0 - self.specular[k]);
            let b = 2.0 * ac * (self.specular[k] * c + self.diffuse_third[k]);
            sum_a += a;
            arm_a += self.arm_b[k] * a;
            normal_b_sum += self.normal_b[k] * b;
            arm_normal_b += self.arm_cross_normal_b[k] * b;
        }
        let force = (sun_b * sum_a + normal_b_sum) * -pressure;
        let torque = (arm_a.cross(sun_b) + arm_normal_b) * -pressure;
        (force, torque)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::surfaces::{box_facets, drag_facets, srp_facets};

    /// On a box with a panel, with mixed coefficients, from directions all round (faces edge-on
    /// included): the regrouped sums equal the facet-by-facet definitions to rounding.
    #[test]
    fn the_regrouped_sums_are_the_facet_by_facet_forces() {
        let mut facets = box_facets([0.1, 0.2, 0.34], 2.2, 0.3, 0.2);
        facets[2].specular = 0.8;
        facets[2].diffuse = 0.1;
        facets[5].cd = 1.5;
        facets.push(Facet {
            area: 0.06,
            normal_b: Vector3::new(0.6, 0.0, 0.8),
            centre_b: Vector3::new(0.2, 0.05, -0.1),
            cd: 2.0,
            specular: 0.05,
            diffuse: 0.6,
        });
        let com = Vector3::new(0.01, -0.02, 0.03);
        let set = FacetSet::new(&facets, &com);
        // Forces to 1e-14 of their size; torques, which cancel between faces, to 1e-14 of the
        // force times the longest arm (0.3 m).
        let close =
            |a: &Vector3<f64>, b: &Vector3<f64>, scale: f64| (a - b).norm() <= 1e-14 * scale;
        let mut seen = 0;
        for i in 0..40 {
            for j in 0..80 {
                let (th, ph) = (i as f64 * std::f64::consts::PI / 39.0, j as f64 * 0.0785);
                let u = Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos());
                let (f0, t0) = drag_facets(&facets, &(u * 7600.0), 3e-12, &com);
                let (f1, t1) = set.drag(&(u * 7600.0), 3e-12);
                let n = f0.norm();
                assert!(close(&f1, &f0, n) && close(&t1, &t0, 0.3 * n), "drag {u:?}");
                let (f0, t0) = srp_facets(&facets, &u, 4.5e-6, &com);
                let (f1, t1) = set.srp(&u, 4.5e-6);
                let n = f0.norm();
                assert!(close(&f1, &f0, n) && close(&t1, &t0, 0.3 * n), "srp {u:?}");
                seen += usize::from(t0.norm() > 0.0);
            }
        }
        assert!(seen > 3000);
        assert_eq!(set.drag(&Vector3::zeros(), 1e-12).0, Vector3::zeros());
    }
}
