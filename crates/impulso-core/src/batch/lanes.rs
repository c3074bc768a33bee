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
//! numbers to the last bit. The RK4 step is `integrators/rk4.rs`'s, with a step size per lane.

use nalgebra::Vector3;

use crate::coupled::{Body, Burn, Coast, N_BURN, N_COAST};
use crate::gravity::{Gravity, PointMass, J2};
use crate::inertia::Diagonal;
use crate::integrators::OdeSystem;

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
        }
    }
}

/// Stage buffers of one step of the eight lanes.
pub struct Stages {
    k1: State,
    k2: State,
    k3: State,
    k4: State,
    tmp: State,
}

impl Stages {
    pub fn new() -> Self {
        let z = [[0.0; LANES]; N_BURN];
        Stages {
            k1: z,
            k2: z,
            k3: z,
            k4: z,
            tmp: z,
        }
    }
}

/// `dy = f(y)` in every lane. The systems are autonomous (no ramps, no environment), so the
/// time passed is immaterial (the ramps' `rate · (t − t_ref)` is `0 · t = +0` at any t ≥ 0).
#[inline(always)]
fn rhs<S: LaneSystem<N>, const N: usize>(par: &Params, y: &State, dy: &mut State) {
    for l in 0..LANES {
        let sys = S::at(par, l);
        let yl: [f64; N] = std::array::from_fn(|n| y[n][l]);
        let mut d = [0.0; N];
        sys.rhs(0.0, &yl, &mut d);
        for n in 0..N {
            dy[n][l] = d[n];
        }
    }
}

/// `out = y + c k` in every lane.
#[inline(always)]
fn stage_argument<const N: usize>(out: &mut State, y: &State, c: &Lanes, k: &State) {
    for n in 0..N {
        for l in 0..LANES {
            out[n][l] = y[n][l] + c[l] * k[n][l];
        }
    }
}

/// One RK4 step of every lane (`rk4::step`'s arithmetic, the step size per lane), the new
/// state corrected (`post_step`) and tested as the scalar path tests it; `ok[l]` turns false
/// on a lane whose state is non-finite or below its minimum radius.
#[inline(always)]
fn step<S: LaneSystem<N>, const N: usize>(
    par: &Params,
    y: &mut State,
    st: &mut Stages,
    ok: &mut [bool; LANES],
) {
    let Stages {
        k1,
        k2,
        k3,
        k4,
        tmp,
    } = st;
    rhs::<S, N>(par, y, k1);
    stage_argument::<N>(tmp, y, &par.half, k1);
    rhs::<S, N>(par, tmp, k2);
    stage_argument::<N>(tmp, y, &par.half, k2);
    rhs::<S, N>(par, tmp, k3);
    stage_argument::<N>(tmp, y, &par.h, k3);
    rhs::<S, N>(par, tmp, k4);
    for n in 0..N {
        for l in 0..LANES {
            y[n][l] += par.sixth[l] * (k1[n][l] + k4[n][l]) + par.third[l] * (k2[n][l] + k3[n][l]);
        }
    }
    for l in 0..LANES {
        let sys = S::at(par, l);
        let mut yl: [f64; N] = std::array::from_fn(|n| y[n][l]);
        sys.post_step(0.0, &mut yl);
        for n in 0..N {
            y[n][l] = yl[n];
        }
        let finite = yl.iter().fold(true, |ok, v| ok & v.is_finite());
        ok[l] &= finite & sys.admissible(&yl);
    }
}

#[inline(always)]
fn steps_of<G: LaneGravity, const GG: bool>(
    firing: bool,
    par: &Params,
    y: &mut State,
    st: &mut Stages,
    count: usize,
    ok: &mut [bool; LANES],
) {
    if firing {
        for _ in 0..count {
            step::<Firing<G, GG>, N_BURN>(par, y, st, ok);
        }
    } else {
        for _ in 0..count {
            step::<Coasting<G, GG>, N_COAST>(par, y, st, ok);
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
            st: &mut Stages,
            count: usize,
            ok: &mut [bool; LANES],
        ) {
            steps_of::<G, GG>(firing, par, y, st, count, ok)
        }
    };
}

// Eight lanes a register, and four.
steps_for!(steps_avx512, "avx512f");
steps_for!(steps_avx2, "avx2");

/// `count` steps of every lane, with the firing system if `firing` (else the coasting one), in
/// the widest vectors the processor has. Neither build fuses multiply-adds: the numbers are the
/// scalar path's in each.
pub fn advance<G: LaneGravity, const GG: bool>(
    firing: bool,
    par: &Params,
    y: &mut State,
    st: &mut Stages,
    count: usize,
    ok: &mut [bool; LANES],
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the processor has AVX-512F (just detected).
            return unsafe { steps_avx512::<G, GG>(firing, par, y, st, count, ok) };
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has AVX2 (just detected).
            return unsafe { steps_avx2::<G, GG>(firing, par, y, st, count, ok) };
        }
    }
    steps_of::<G, GG>(firing, par, y, st, count, ok)
}
