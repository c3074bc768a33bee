//! Eight problems side by side (structure of arrays): each state component and each constant of
//! the right-hand side is an array over the eight lanes, so that every loop over the lanes is
//! one vector operation (AVX-512: eight f64 in one register) and a step of eight satellites
//! costs about what a step of one does in scalar code.
//!
//! The right-hand side is not written again here: each lane's loop body is the reference
//! model's own (`coupled::Coast` / `coupled::Burn`), built from the lane's constants and called
//! on the lane's state, which the compiler's loop vectoriser turns into vector code across the
//! lanes (SLP, which packs within one lane, stays off: `.cargo/config.toml`). The same source
//! in the same order, with no fused multiply-adds in either, gives each lane the scalar path's
//! numbers to the last bit. The RK4 step is `integrators/rk4.rs`'s arithmetic, with a step size
//! per lane, and a lane's whole step is the body of the loop over the lanes (see [`step`]).

use nalgebra::Vector3;

use crate::dynamics::coupled::{Body, Burn, Coast, N_BURN, N_COAST};
use crate::dynamics::gravity::{Gravity, PointMass, J2};
use crate::dynamics::inertia::Diagonal;
use crate::integrators::{turn_limit_sq, OdeSystem, TURN_STOP, TURN_WARN};

/// Problems per group: one AVX-512 register of f64.
pub const LANES: usize = 8;

/// One quantity of every lane.
pub type Lanes = [f64; LANES];

/// The state of the eight lanes, component by component (the firing system's 18; the
/// coasting system uses the first 13).
pub type State = [Lanes; N_BURN];

/// A gravity field the lanes can carry: its constants, one array per constant.
pub trait LaneGravity: Gravity {
    fn of(par: &Params, l: usize) -> Self;
    fn store(&self, par: &mut Params, l: usize);
}

impl LaneGravity for PointMass {
    #[inline(always)]
    fn of(par: &Params, l: usize) -> Self {
        PointMass { mu: par.mu[l] }
    }
    fn store(&self, par: &mut Params, l: usize) {
        par.mu[l] = self.mu;
    }
}

impl LaneGravity for J2 {
    #[inline(always)]
    fn of(par: &Params, l: usize) -> Self {
        J2 {
            mu: par.mu[l],
            c2: par.c2[l],
        }
    }
    fn store(&self, par: &mut Params, l: usize) {
        par.mu[l] = self.mu;
        par.c2[l] = self.c2;
    }
}

/// The constants of the lanes' right-hand sides and steps: the problem's (field, inertia), the
/// segment's (thrusters' loads, step size).
#[derive(Debug, Clone)]
pub struct Params {
    pub mu: Lanes,
    pub c2: Lanes,
    pub mu3: Lanes,
    pub min_radius_sq: Lanes,
    pub ratio: [Lanes; 3],
    pub inv: [Lanes; 3],
    pub force_b: [Lanes; 3],
    pub alpha_b: [Lanes; 3],
    pub mdot: Lanes,
    pub thrust_sum: Lanes,
    pub mass0_scaling: Lanes,
    pub h: Lanes,
    pub half: Lanes,
    pub sixth: Lanes,
    pub third: Lanes,
    /// |ω|² past which a step turns the body more than `rk4::TURN_WARN` (recorded, [`Turns`])
    /// and `rk4::TURN_STOP` (the lane leaves its problem to the scalar path, which stops).
    pub turn_sq: Lanes,
    pub stop_sq: Lanes,
}

/// The first step of a call to [`advance`] past the turn `rk4::TURN_WARN`, per lane: its index
/// from the call's `base` (infinite: none), and |ω|² at its end.
pub struct Turns {
    pub first: Lanes,
    pub rate_sq: Lanes,
}

impl Turns {
    pub fn none() -> Self {
        Turns {
            first: [f64::INFINITY; LANES],
            rate_sq: [0.0; LANES],
        }
    }
}

impl Params {
    /// Every lane idle: a unit field and body, no step (an idle lane's state stays put).
    pub fn idle() -> Self {
        let zero = [0.0; LANES];
        Params {
            mu: [1.0; LANES],
            c2: zero,
            mu3: [3.0; LANES],
            min_radius_sq: zero,
            ratio: [zero; 3],
            inv: [[1.0; LANES]; 3],
            force_b: [zero; 3],
            alpha_b: [zero; 3],
            mdot: zero,
            thrust_sum: zero,
            mass0_scaling: zero,
            h: zero,
            half: zero,
            sixth: zero,
            third: zero,
            turn_sq: [f64::INFINITY; LANES],
            stop_sq: [f64::INFINITY; LANES],
        }
    }

    /// Lane `l` as the scalar path's body (the terms its right-hand side reads).
    #[inline(always)]
    pub fn body<G: LaneGravity>(&self, l: usize) -> Body<G, Diagonal, ()> {
        Body {
            gravity: G::of(self, l),
            inertia: Diagonal {
                ratio: [self.ratio[0][l], self.ratio[1][l], self.ratio[2][l]],
                inv: [self.inv[0][l], self.inv[1][l], self.inv[2][l]],
            },
            env: (),
            attitude_held: false,
            mu3: self.mu3[l],
            min_radius_sq: self.min_radius_sq[l],
            body_radius: 0.0,
            omega_floor: 0.0,
        }
    }

    /// Lane `l` takes a problem's body.
    pub fn set_body<G: LaneGravity>(&mut self, l: usize, body: &Body<G, Diagonal, ()>) {
        body.gravity.store(self, l);
        self.mu3[l] = body.mu3;
        self.min_radius_sq[l] = body.min_radius_sq;
        for k in 0..3 {
            self.ratio[k][l] = body.inertia.ratio[k];
            self.inv[k][l] = body.inertia.inv[k];
        }
    }

    /// Lane `l` takes a segment: its firing system (None: coasting) and its step.
    pub fn set_segment<G: LaneGravity, const GG: bool>(
        &mut self,
        l: usize,
        burn: Option<&Burn<G, Diagonal, (), GG>>,
        h: f64,
    ) {
        let (force_b, alpha_b, mdot, thrust_sum, m0) = match burn {
            Some(b) => (b.force_b, b.alpha_b, b.mdot, b.thrust_sum, b.mass0_scaling),
            None => (Vector3::zeros(), Vector3::zeros(), 0.0, 0.0, 0.0),
        };
        for k in 0..3 {
            self.force_b[k][l] = force_b[k];
            self.alpha_b[k][l] = alpha_b[k];
        }
        self.mdot[l] = mdot;
        self.thrust_sum[l] = thrust_sum;
        self.mass0_scaling[l] = m0;
        // As `rk4::run` has them.
        self.h[l] = h;
        self.half[l] = 0.5 * h;
        self.sixth[l] = h / 6.0;
        self.third[l] = h / 3.0;
        // As `rk4::run` has them (infinite for an idle lane's h = 0).
        self.turn_sq[l] = turn_limit_sq(TURN_WARN, h);
        self.stop_sq[l] = turn_limit_sq(TURN_STOP, h);
    }
}

/// Which of the reference model's systems a lane runs: built from the lane's constants.
pub trait LaneSystem<const N: usize> {
    type Sys: OdeSystem<N>;
    fn at(par: &Params, l: usize) -> Self::Sys;
}

/// Coasting lanes (13 states).
pub struct Coasting<G, const GG: bool>(std::marker::PhantomData<G>);

/// Firing lanes (18 states). A lane that coasts has zero loads here, which leaves its first 13
/// slopes exactly the coasting ones (`x + 0`) and its mass and Δv exactly constant.
pub struct Firing<G, const GG: bool>(std::marker::PhantomData<G>);

impl<G: LaneGravity, const GG: bool> LaneSystem<N_COAST> for Coasting<G, GG> {
    type Sys = Coast<G, Diagonal, (), GG>;
    #[inline(always)]
    fn at(par: &Params, l: usize) -> Self::Sys {
        // The mass terms feed the environment's loads only (none here).
        Coast {
            body: par.body(l),
            mass: 0.0,
            inv_mass: 0.0,
            inv_k: 0.0,
        }
    }
}

impl<G: LaneGravity, const GG: bool> LaneSystem<N_BURN> for Firing<G, GG> {
    type Sys = Burn<G, Diagonal, (), GG>;
    #[inline(always)]
    fn at(par: &Params, l: usize) -> Self::Sys {
        let v = |a: &[Lanes; 3]| Vector3::new(a[0][l], a[1][l], a[2][l]);
        // `1/m` from the state, also without mass flow: the mass is then exactly constant, so
        // it equals the scalar path's constant `1/m`.
        Burn {
            body: par.body(l),
            force_b: v(&par.force_b),
            alpha_b: v(&par.alpha_b),
            mdot: par.mdot[l],
            thrust_sum: par.thrust_sum[l],
            mass0_scaling: par.mass0_scaling[l],
            inv_mass_const: None,
            force_rate_b: Vector3::zeros(),
            alpha_rate_b: Vector3::zeros(),
            mdot_rate: 0.0,
            thrust_sum_rate: 0.0,
            t_ref: 0.0,
            t_offset: 0.0,
        }
    }
}

/// A lane's step sizes, as `rk4::run` has them.
#[derive(Clone, Copy)]
struct Step {
    h: f64,
    half: f64,
    sixth: f64,
    third: f64,
}

/// One RK4 step of one lane's state: `rk4::step`'s arithmetic, the new state corrected
/// (`post_step`); whether it is finite and in the model's domain, as the scalar path tests it,
/// and |ω|² at its end (the scalar path's turn of the step, `rk4::run`).
/// The systems are autonomous here (no ramps, no environment), so the time passed is immaterial
/// (the ramps' `rate · (t − t_ref)` is `0 · t = +0` at any t ≥ 0).
#[inline(always)]
fn rk4_step<S: OdeSystem<N>, const N: usize>(sys: &S, y: &mut [f64; N], c: Step) -> (bool, f64) {
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) =
        ([0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N]);
    sys.rhs(0.0, y, &mut k1);
    for n in 0..N {
        tmp[n] = y[n] + c.half * k1[n];
    }
    sys.rhs(0.0, &tmp, &mut k2);
    for n in 0..N {
        tmp[n] = y[n] + c.half * k2[n];
    }
    sys.rhs(0.0, &tmp, &mut k3);
    for n in 0..N {
        tmp[n] = y[n] + c.h * k3[n];
    }
    sys.rhs(0.0, &tmp, &mut k4);
    for n in 0..N {
        y[n] += c.sixth * (k1[n] + k4[n]) + c.third * (k2[n] + k3[n]);
    }
    sys.post_step(0.0, y);
    let good = y.iter().fold(true, |ok, v| ok & v.is_finite()) & sys.admissible(y);
    (good, sys.turn_rate_sq(y))
}

/// Step `i` of every lane; `ok[l]` turns false on a lane whose state left the domain or that
/// turns past `rk4::TURN_STOP`, `turns` records the first past `rk4::TURN_WARN`. The whole step
/// is the body of one loop over the lanes, which the loop vectoriser widens: a loop over the
/// lanes per stage combination would be unrolled first (eight short iterations) and then
/// vectorised across the components, with gathers.
#[inline(always)]
fn step<S: LaneSystem<N>, const N: usize>(
    par: &Params,
    y: &mut State,
    ok: &mut [bool; LANES],
    turns: &mut Turns,
    i: f64,
) {
    for l in 0..LANES {
        let sys = S::at(par, l);
        let mut yl: [f64; N] = std::array::from_fn(|n| y[n][l]);
        let c = Step {
            h: par.h[l],
            half: par.half[l],
            sixth: par.sixth[l],
            third: par.third[l],
        };
        let (good, rate_sq) = rk4_step(&sys, &mut yl, c);
        for n in 0..N {
            y[n][l] = yl[n];
        }
        ok[l] &= good & (rate_sq <= par.stop_sq[l]);
        // Selects, not branches: the loop stays one vector body.
        let first = (rate_sq > par.turn_sq[l]) & (turns.first[l] == f64::INFINITY);
        turns.first[l] = if first { i } else { turns.first[l] };
        turns.rate_sq[l] = if first { rate_sq } else { turns.rate_sq[l] };
    }
}

#[inline(always)]
fn steps_of<G: LaneGravity, const GG: bool>(
    firing: bool,
    par: &Params,
    y: &mut State,
    count: usize,
    ok: &mut [bool; LANES],
    turns: &mut Turns,
    base: usize,
) {
    if firing {
        for i in base..base + count {
            step::<Firing<G, GG>, N_BURN>(par, y, ok, turns, i as f64);
        }
    } else {
        for i in base..base + count {
            step::<Coasting<G, GG>, N_COAST>(par, y, ok, turns, i as f64);
        }
    }
}

/// The step loop compiled for a target feature (`$feature`: one vector width).
macro_rules! steps_for {
    ($name:ident, $feature:literal) => {
        /// [`steps_of`] compiled with the target feature in its name.
        ///
        /// # Safety
        /// The processor must have that feature.
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = $feature)]
        unsafe fn $name<G: LaneGravity, const GG: bool>(
            firing: bool,
            par: &Params,
            y: &mut State,
            count: usize,
            ok: &mut [bool; LANES],
            turns: &mut Turns,
            base: usize,
        ) {
            steps_of::<G, GG>(firing, par, y, count, ok, turns, base)
        }
    };
}

// Eight lanes a register, and four.
steps_for!(steps_avx512, "avx512f");
steps_for!(steps_avx2, "avx2");

/// `count` steps of every lane, with the firing system if `firing` (else the coasting one), in
/// the widest vectors the processor has; `turns` counts them from `base`. Neither build fuses
/// multiply-adds: the numbers are the scalar path's in each.
pub fn advance<G: LaneGravity, const GG: bool>(
    firing: bool,
    par: &Params,
    y: &mut State,
    count: usize,
    ok: &mut [bool; LANES],
    turns: &mut Turns,
    base: usize,
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the processor has AVX-512F (just detected).
            return unsafe { steps_avx512::<G, GG>(firing, par, y, count, ok, turns, base) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2 (just detected).
            return unsafe { steps_avx2::<G, GG>(firing, par, y, count, ok, turns, base) };
        }
    }
    steps_of::<G, GG>(firing, par, y, count, ok, turns, base)
}
