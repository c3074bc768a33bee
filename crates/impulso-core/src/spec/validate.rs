//! The engine's own checks of a [`Problem`] and of its control: the Python scenario checks the
//! user's fields first; these guard the core against any caller. Each part of the problem has
//! its check, run in the order below (the first error found is the one reported).

use super::control::{ControlSpec, Law, ModeKind, ModulationSpec, MAX_WN_PERIOD};
use super::thrusters::validate_failures;
use super::{AttitudeModel, Method, Problem, MAX_OUTPUT_ROWS};
use crate::error::{Error, Result};

fn finite(field: &str, x: f64) -> Result<()> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(field, "must be a finite number"))
    }
}

fn positive(field: &str, x: f64) -> Result<()> {
    finite(field, x)?;
    if x > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(field, "must be greater than 0"))
    }
}

pub(crate) fn finite_all(field: &str, xs: &[f64]) -> Result<()> {
    for (k, &x) in xs.iter().enumerate() {
        finite(&format!("{field}[{k}]"), x)?;
    }
    Ok(())
}

impl Problem {
    /// The engine's own checks. The Python scenario checks the user's fields first; these
    /// guard the core against any caller.
    pub fn validate(&self) -> Result<()> {
        self.check_output()?;
        self.check_body()?;
        self.check_inertia()?;
        self.check_thrusters()?;
        self.check_firings()?;
        self.check_initial_state()?;
        self.check_integrator()?;
        self.check_actuators()?;
        Ok(())
    }

    /// Positive duration and output step, and no more rows than the table may hold.
    fn check_output(&self) -> Result<()> {
        positive("duration", self.duration)?;
        positive("output_step", self.output_step)?;
        // The table is allocated up front: bound it (200 bytes a row) before anything else.
        let rows = self.duration / self.output_step;
        if !(rows <= MAX_OUTPUT_ROWS as f64) {
            return Err(Error::invalid(
                "output_step",
                format!("gives {rows:.3e} output rows; at most {MAX_OUTPUT_ROWS} (raise output_step or shorten duration)"),
            ));
        }
        if let Some(times) = &self.output_times {
            if times.len() > MAX_OUTPUT_ROWS {
                return Err(Error::invalid(
                    "output_times",
                    format!("at most {MAX_OUTPUT_ROWS} times"),
                ));
            }
            finite_all("output_times", times)?;
            for (k, &t) in times.iter().enumerate() {
                if !(0.0..=self.duration).contains(&t) {
                    return Err(Error::invalid(
                        format!("output_times[{k}]"),
                        "must be within 0..=duration",
                    ));
                }
                if k > 0 && !(t > times[k - 1]) {
                    return Err(Error::invalid(
                        format!("output_times[{k}]"),
                        "must be greater than the time before it",
                    ));
                }
            }
        }
        Ok(())
    }

    /// The central body and its zonal degree.
    fn check_body(&self) -> Result<()> {
        positive("body.mu", self.body.mu)?;
        positive("body.radius", self.body.radius)?;
        finite_all("body.j", &self.body.j)?;
        if self.zonal_degree > 6 {
            return Err(Error::invalid("zonal_degree", "must be at most 6"));
        }
        if self.zonal_degree >= 2 && self.body.j.len() < self.zonal_degree - 1 {
            return Err(Error::invalid(
                "body.j",
                format!("needs J2..J{}", self.zonal_degree),
            ));
        }
        Ok(())
    }

    /// The mass and the inertia: finite, symmetric, positive definite, well conditioned, a
    /// physical body, and diagonal for the thesis's model.
    fn check_inertia(&self) -> Result<()> {
        positive("mass", self.mass)?;
        for (i, row) in self.inertia_b.iter().enumerate() {
            finite_all(&format!("inertia_b[{i}]"), row)?;
        }
        let m = nalgebra::Matrix3::from(self.inertia_b).transpose();
        if (m - m.transpose()).abs().max() > 1e-12 * m.abs().max() {
            return Err(Error::invalid("inertia_b", "must be symmetric"));
        }
        let eig = m.symmetric_eigenvalues();
        if eig.iter().any(|&l| !(l > 0.0)) {
            return Err(Error::invalid("inertia_b", "must be positive definite"));
        }
        let (l1, l2, l3) = (eig[0], eig[1], eig[2]);
        let (lo, hi) = (l1.min(l2).min(l3), l1.max(l2).max(l3));
        if !(1.0 / lo).is_finite() || hi > 1e12 * lo {
            return Err(Error::invalid(
                "inertia_b",
                format!("is ill-conditioned (principal moments {lo:e} to {hi:e} kg·m²)"),
            ));
        }
        let tol = 1e-9 * (l1 + l2 + l3);
        if l1 + l2 < l3 - tol || l2 + l3 < l1 - tol || l1 + l3 < l2 - tol {
            return Err(Error::invalid(
                "inertia_b",
                "principal moments must satisfy the triangle inequality",
            ));
        }
        if self.model == AttitudeModel::ThesisLinear
            && (0..3).any(|i| (0..3).any(|j| i != j && self.inertia_b[i][j] != 0.0))
        {
            return Err(Error::invalid(
                "inertia_b",
                "thesis_linear needs principal body axes (a diagonal inertia)",
            ));
        }
        Ok(())
    }

    /// The centre of mass and the thruster table.
    fn check_thrusters(&self) -> Result<()> {
        finite_all("com_b", &self.com_b)?;
        for (k, t) in self.thrusters.iter().enumerate() {
            finite_all(&format!("thrusters[{k}].position_b"), &t.position_b)?;
            finite_all(&format!("thrusters[{k}].direction_b"), &t.direction_b)?;
            let n = t.direction_b.iter().map(|x| x * x).sum::<f64>().sqrt();
            if (n - 1.0).abs() > 1e-9 {
                return Err(Error::invalid(
                    format!("thrusters[{k}].direction_b"),
                    "must be a unit vector",
                ));
            }
            finite(&format!("thrusters[{k}].thrust"), t.thrust)?;
            if t.thrust < 0.0 {
                return Err(Error::invalid(
                    format!("thrusters[{k}].thrust"),
                    "must not be negative",
                ));
            }
            if let Some(isp) = t.isp {
                positive(&format!("thrusters[{k}].isp"), isp)?;
            }
        }
        Ok(())
    }

    /// The hand-written firings: a known thruster over a forward interval from 0 on.
    fn check_firings(&self) -> Result<()> {
        for (k, f) in self.firings.iter().enumerate() {
            if f.thruster >= self.thrusters.len() {
                return Err(Error::invalid(
                    format!("firings[{k}].thruster"),
                    format!("there are {} thrusters", self.thrusters.len()),
                ));
            }
            finite(&format!("firings[{k}].start"), f.start)?;
            finite(&format!("firings[{k}].end"), f.end)?;
            if f.start < 0.0 {
                return Err(Error::invalid(
                    format!("firings[{k}].start"),
                    "must not be negative",
                ));
            }
            if !(f.end > f.start) {
                return Err(Error::invalid(
                    format!("firings[{k}].end"),
                    "must be greater than start",
                ));
            }
        }
        Ok(())
    }

    /// The initial state: finite, a unit quaternion, above the minimum altitude.
    fn check_initial_state(&self) -> Result<()> {
        finite_all("r_eci", &self.r_eci)?;
        finite_all("v_eci", &self.v_eci)?;
        finite_all("q_eci_from_b", &self.q_eci_from_b)?;
        finite_all("omega_b", &self.omega_b)?;
        let qn = self.q_eci_from_b.iter().map(|x| x * x).sum::<f64>().sqrt();
        if (qn - 1.0).abs() > 1e-9 {
            return Err(Error::invalid("q_eci_from_b", "must be a unit quaternion"));
        }
        let r = self.r_eci.iter().map(|x| x * x).sum::<f64>().sqrt();
        if r - self.body.radius < self.min_altitude {
            return Err(Error::invalid("r_eci", "starts below the minimum altitude"));
        }
        finite("min_altitude", self.min_altitude)?;
        Ok(())
    }

    /// The integrator's method, steps and tolerance.
    fn check_integrator(&self) -> Result<()> {
        let it = &self.integrator;
        match it.method {
            Method::Rk4 => match it.step {
                Some(h) => positive("integrator.step", h)?,
                None => return Err(Error::invalid("integrator.step", "rk4 needs a step")),
            },
            Method::Dopri5 | Method::Dop853 => {
                positive("integrator.rtol", it.rtol)?;
                if it.rtol < 1e-14 {
                    return Err(Error::invalid("integrator.rtol", "must be at least 1e-14"));
                }
                if let Some(h) = it.step {
                    positive("integrator.step", h)?;
                }
            }
        }
        if let Some(h) = it.max_step {
            positive("integrator.max_step", h)?;
        }
        if it.max_steps == 0 {
            return Err(Error::invalid(
                "integrator.max_steps",
                "must be greater than 0",
            ));
        }
        Ok(())
    }

    /// The failures, the valves' ramps, the control and the Earth's orientation.
    fn check_actuators(&self) -> Result<()> {
        validate_failures(&self.failures, self.thrusters.len())?;
        self.valves.validate(self.duration)?;
        if !self.valves.is_instant() && self.model != AttitudeModel::Nonlinear {
            return Err(Error::invalid(
                "valves",
                "ramps need the nonlinear attitude model",
            ));
        }
        if let Some(c) = &self.control {
            if self.model != AttitudeModel::Nonlinear {
                return Err(Error::invalid(
                    "control",
                    "needs the nonlinear attitude model",
                ));
            }
            c.validate(
                self.thrusters.len(),
                [
                    self.inertia_b[0][0],
                    self.inertia_b[1][1],
                    self.inertia_b[2][2],
                ],
            )?;
        }
        if let Some(e) = &self.earth_orientation {
            e.validate(self.duration)?;
        }
        Ok(())
    }
}

impl ControlSpec {
    /// `inertia_diagonal`: the moments about the body axes, kg·m² (explicit gains are checked
    /// against them).
    pub fn validate(&self, thrusters: usize, inertia_diagonal: [f64; 3]) -> Result<()> {
        self.check_loop()?;
        self.check_gains(inertia_diagonal)?;
        self.check_parts(thrusters)?;
        self.check_modes()?;
        if let Law::Mpc(mpc) = &self.law {
            mpc.validate()?;
        }
        Ok(())
    }

    /// The period, the minimum on-time and the loop's ωn and ζ against the control rate.
    fn check_loop(&self) -> Result<()> {
        let finite_pos = |x: f64| x.is_finite() && x > 0.0;
        // A run shorter than one period has one tick, whose command holds to the end.
        if !finite_pos(self.period) {
            return Err(Error::invalid("control.period", "must be positive"));
        }
        if !(self.min_on_time.is_finite()
            && self.min_on_time >= 0.0
            && self.min_on_time <= self.period)
        {
            return Err(Error::invalid(
                "control.min_on_time",
                "must be from 0 to the control period",
            ));
        }
        if !finite_pos(self.natural_frequency) || !finite_pos(self.damping) {
            return Err(Error::invalid(
                "control.natural_frequency",
                "and damping must be positive",
            ));
        }
        if self.natural_frequency * self.period > MAX_WN_PERIOD {
            return Err(Error::invalid(
                "control.natural_frequency",
                format!("ωn·T = {:.3} exceeds {MAX_WN_PERIOD}: the loop is too fast for the control rate", self.natural_frequency * self.period),
            ));
        }
        Ok(())
    }

    /// Explicit gains come together, positive, within the same bound on every axis.
    fn check_gains(&self, inertia_diagonal: [f64; 3]) -> Result<()> {
        match (self.kp, self.kd) {
            (None, None) => {}
            (Some(kp), Some(kd)) => {
                for k in 0..3 {
                    if !(kp[k].is_finite() && kp[k] > 0.0 && kd[k].is_finite() && kd[k] > 0.0) {
                        return Err(Error::invalid(
                            "control.kp",
                            "and kd must be positive on every axis",
                        ));
                    }
                    // Each axis closes as I θ̈ + Kd θ̇ + Kp θ = 0: its ωn meets the same bound.
                    let wn_t = (kp[k] / inertia_diagonal[k]).sqrt() * self.period;
                    if !(wn_t <= MAX_WN_PERIOD) {
                        return Err(Error::invalid(
                            "control.kp",
                            format!("about body axis {k}: ωn·T = {wn_t:.3} exceeds {MAX_WN_PERIOD}: the loop is too fast for the control rate"),
                        ));
                    }
                }
            }
            _ => return Err(Error::invalid("control.kp", "and kd come together")),
        }
        Ok(())
    }

    /// The modulator, the sensors, the nominal table, the thrusters and the external law.
    fn check_parts(&self, thrusters: usize) -> Result<()> {
        self.modulation.validate()?;
        if matches!(self.law, Law::Mpc(_)) && self.modulation != ModulationSpec::Remainder {
            return Err(Error::invalid(
                "control.modulation",
                "law: mpc plans pulses for the remainder modulator",
            ));
        }
        self.sensors.validate()?;
        if let Some(nominal) = &self.nominal_thrusters {
            if nominal.len() != thrusters {
                return Err(Error::invalid(
                    "control.nominal_thrusters",
                    format!("must list the {thrusters} thrusters"),
                ));
            }
        }
        if thrusters == 0 {
            return Err(Error::invalid("control", "needs thrusters"));
        }
        if let Some(e) = &self.external {
            e.validate()?;
        } else if self.modes.is_empty() {
            return Err(Error::invalid(
                "control.modes",
                "must list at least one mode",
            ));
        }
        Ok(())
    }

    /// The modes: in order from 0, each with what its kind needs, unit axes and quaternions.
    fn check_modes(&self) -> Result<()> {
        let mut last = 0.0;
        for (k, m) in self.modes.iter().enumerate() {
            if !(m.start.is_finite() && m.start >= last) {
                return Err(Error::invalid(
                    format!("control.modes[{k}].start"),
                    "must be at least 0 and in order",
                ));
            }
            last = m.start;
            if m.mode == ModeKind::Burn {
                if !(m.dv.is_finite() && m.dv > 0.0) {
                    return Err(Error::invalid(
                        format!("control.modes[{k}].dv"),
                        "a burn needs a positive Δv",
                    ));
                }
                if !(m.align.is_finite() && m.align > 0.0 && m.align < std::f64::consts::PI) {
                    return Err(Error::invalid(
                        format!("control.modes[{k}].align"),
                        "must be an angle above 0 and below π",
                    ));
                }
            }
            if m.mode == ModeKind::Slew && !(m.max_rate.is_finite() && m.max_rate > 0.0) {
                return Err(Error::invalid(
                    format!("control.modes[{k}].max_rate"),
                    "a slew needs a positive rate limit",
                ));
            }
            for (name, v) in [("axis_b", m.axis_b), ("direction_eci", m.direction_eci)] {
                let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                if !(n.is_finite() && (n - 1.0).abs() < 1e-9) {
                    return Err(Error::invalid(
                        format!("control.modes[{k}].{name}"),
                        "must be a unit vector",
                    ));
                }
            }
            let n = m
                .q_ref_from_target
                .iter()
                .map(|x| x * x)
                .sum::<f64>()
                .sqrt();
            if !((n - 1.0).abs() < 1e-9) {
                return Err(Error::invalid(
                    format!("control.modes[{k}].q_ref_from_target"),
                    "must be a unit quaternion",
                ));
            }
        }
        Ok(())
    }
}
