//! One problem in one lane of a group: what the scalar path keeps per run (its segments, the
//! step count and size of the segment, its rows, its counts), kept apart from the vector state
//! so that the lanes' step loop holds none of it.
//!
//! A lane does what `propagate::Coupled` does, segment by segment: the same `rk4::run` division
//! of a segment into equal steps, the same systems (`coupled::Coast` / `Burn`) for the rows, the
//! same recorder for the table. What is rare is left to the scalar path: a lane whose state
//! leaves the domain (reentry, non-finite) or that would run past `max_steps` is run again
//! from its start by `propagate`, which gives the error (or the truncated run) exactly.

use std::time::Instant;

use nalgebra::Vector3;

use crate::actuators::failures;
use crate::actuators::thrusters::{segments, Loads, Segment, Thruster};
use crate::dynamics::coupled::{Body, Burn, Coast, N_BURN, N_COAST};
use crate::dynamics::gravity::{PointMass, J2};
use crate::dynamics::inertia::Diagonal;
use crate::error::Result;
use crate::integrators::{shown_step, FastTurn, OdeSystem, Stats};
use crate::propagate::{body_of, initial_state, thrusters_of, Control, Output, Recorder};
use crate::spec::Problem;

use super::lanes::{LaneGravity, Params, State};

/// A field the batch runs, built from a problem as `propagate::coupled` builds it.
pub trait FieldOf: LaneGravity {
    fn of_problem(p: &Problem) -> Self;
}

impl FieldOf for PointMass {
    fn of_problem(p: &Problem) -> Self {
        PointMass { mu: p.body.mu }
    }
}

impl FieldOf for J2 {
    fn of_problem(p: &Problem) -> Self {
        J2::new(
            p.body.mu,
            p.body.radius,
            p.body.j.first().copied().unwrap_or(0.0),
        )
    }
}

/// What a lane needs after a segment start or an event.
pub enum Next {
    /// More steps of the current segment.
    Stepping,
    /// The run is over: [`Lane::finish`].
    Done,
    /// Leave this problem to the scalar path.
    Fallback,
}

pub struct Lane<'p, 'c, 'a, G: FieldOf, const GG: bool> {
    /// The problem's index in its group.
    pub index: usize,
    p: &'p Problem,
    body: Body<G, Diagonal, ()>,
    thrusters: Vec<Thruster>,
    segs: Vec<Segment>,
    seg: usize,
    /// The current segment's firing system (None: coasting).
    burn: Option<Burn<G, Diagonal, (), GG>>,
    /// Steps taken in the current segment, of `count`, each `h` long.
    taken: u64,
    count: u64,
    h: f64,
    /// The step of the segment that reaches the next row (0: none in this segment).
    row_step: u64,
    rec: Recorder<'c, 'a>,
    stats: Stats,
    impulse: f64,
    started: Instant,
}

/// Lane `l`'s state.
fn lane_of(y: &State, l: usize) -> [f64; N_BURN] {
    std::array::from_fn(|n| y[n][l])
}

fn coast_part(y: &[f64; N_BURN]) -> [f64; N_COAST] {
    std::array::from_fn(|n| y[n])
}

impl<'p, 'c, 'a, G: FieldOf, const GG: bool> Lane<'p, 'c, 'a, G, GG> {
    /// Puts problem `p` (eligible: `batch::kind_of`) into lane `l` and starts its first segment.
    pub fn load(
        index: usize,
        p: &'p Problem,
        ctl: &'c mut Control<'a>,
        par: &mut Params,
        l: usize,
        y: &mut State,
    ) -> Result<(Self, Next)> {
        let started = Instant::now();
        let m = &p.inertia_b;
        let inertia = Diagonal::new([m[0][0], m[1][1], m[2][2]])?;
        let body = body_of(p, G::of_problem(p), inertia, ());
        let rec = Recorder::new(p, ctl, None)?;
        let y0 = initial_state(p);
        for n in 0..N_BURN {
            y[n][l] = y0[n];
        }
        par.set_body(l, &body);
        let mut lane = Lane {
            index,
            p,
            body,
            thrusters: thrusters_of(p),
            segs: failures::apply(&p.failures, segments(&p.firings, p.duration)),
            seg: 0,
            burn: None,
            taken: 0,
            count: 0,
            h: 0.0,
            row_step: 0,
            rec,
            stats: Stats::default(),
            impulse: 0.0,
            started,
        };
        let next = lane.enter(par, l, y);
        Ok((lane, next))
    }

    /// Whether the current segment fires a thruster.
    pub fn firing(&self) -> bool {
        self.burn.is_some()
    }

    /// Steps until this lane needs attention: a row or the segment's end.
    pub fn until(&self) -> u64 {
        let end = if self.row_step > 0 {
            self.row_step
        } else {
            self.count
        };
        end - self.taken
    }

    /// Whether a row falls in the `run`-th step from now (its dense output needs the state
    /// before that step).
    pub fn row_in(&self, run: u64) -> bool {
        self.row_step > 0 && self.row_step == self.taken + run
    }

    pub fn stepped(&mut self, run: u64) {
        self.taken += run;
    }

    /// Step `i` (from 0) of the run about to be counted turned the body past `rk4::TURN_WARN`,
    /// with |ω|² = `rate_sq` at its end: recorded if it is the first, as `rk4::run` records it.
    pub fn turned(&mut self, i: u64, rate_sq: f64) {
        if self.stats.fast_turn.is_none() {
            self.stats.fast_turn = Some(FastTurn {
                t: self.end_of(self.taken + i + 1),
                rate: rate_sq.sqrt(),
                step: self.h,
            });
        }
    }

    /// The time the lane has reached.
    pub fn time(&self) -> f64 {
        self.end_of(self.taken)
    }

    /// The end of step `i` of the current segment, as `rk4::run` stamps it (0: its start).
    fn end_of(&self, i: u64) -> f64 {
        let seg = self.segs[self.seg.min(self.segs.len() - 1)];
        if i == self.count {
            seg.t1
        } else {
            seg.t0 + i as f64 * self.h
        }
    }

    fn coast(&self, mass: f64) -> Coast<G, Diagonal, (), GG> {
        let p = self.p;
        Coast::new(self.body, mass, p.mass, p.inertia_scales_with_mass)
    }

    /// Starts segment `self.seg` (and skips empty ones), as `Coupled::segment` does: its
    /// impulse, its rows at the start, its first evaluation, its step count and size.
    fn enter(&mut self, par: &mut Params, l: usize, y: &State) -> Next {
        let p = self.p;
        loop {
            let Some(&seg) = self.segs.get(self.seg) else {
                return Next::Done;
            };
            let yl = lane_of(y, l);
            self.burn = (seg.mask != 0).then(|| {
                let loads = Loads::of(&self.thrusters, seg.mask);
                self.impulse += loads.thrust_sum * (seg.t1 - seg.t0);
                Burn::new(
                    self.body,
                    &loads,
                    yl[13],
                    p.mass,
                    p.inertia_scales_with_mass,
                )
            });
            match &self.burn {
                Some(b) => self.rec.rows_at_start(&seg, || b.sample(&yl)),
                None => {
                    let (sys, yc) = (self.coast(yl[13]), coast_part(&yl));
                    self.rec.rows_at_start(&seg, || sys.sample(&yc));
                }
            }
            let len = seg.t1 - seg.t0;
            if len == 0.0 {
                self.seg += 1;
                continue;
            }
            let Some(h_max) = p.integrator.step else {
                return Next::Fallback;
            };
            let n = (len / h_max - 1e-9).ceil().max(1.0);
            let count = n as u64;
            if self.stats.steps.saturating_add(count) > p.integrator.max_steps {
                return Next::Fallback;
            }
            self.h = len / n;
            self.count = count;
            self.taken = 0;
            // The segment's first stage, then four evaluations a step (`integrators`).
            self.stats.steps += count;
            self.stats.evaluations += 1 + 4 * count;
            par.set_segment(l, self.burn.as_ref(), self.h);
            self.row_step = self.row_step_of();
            return Next::Stepping;
        }
    }

    /// The first step of the segment, after those taken, that ends at or after the next row
    /// (where the scalar path's wake time shows it); 0 when the row is not in this segment (a
    /// row on the segment's end belongs to the next segment's start, but for the run's end).
    fn row_step_of(&self) -> u64 {
        let tr = self.rec.next_row();
        let seg = self.segs[self.seg];
        let last = self.seg + 1 == self.segs.len();
        if !(tr < seg.t1 || (last && tr == seg.t1)) || self.taken >= self.count {
            return 0;
        }
        let first = self.taken + 1;
        let guess = ((tr - seg.t0) / self.h).ceil();
        let mut i = if guess >= first as f64 {
            (guess as u64).min(self.count)
        } else {
            first
        };
        while i > first && self.end_of(i - 1) >= tr {
            i -= 1;
        }
        while i < self.count && self.end_of(i) < tr {
            i += 1;
        }
        i
    }

    /// After the steps that bring `until` to 0: the rows of the last step, the next segment.
    /// Err only when the caller's cancel flag is raised.
    pub fn event(&mut self, par: &mut Params, l: usize, y: &State, y_prev: &State) -> Result<Next> {
        if self.taken == self.row_step {
            self.rows(l, y, y_prev)?;
            self.row_step = self.row_step_of();
        }
        if self.taken == self.count {
            self.seg += 1;
            return Ok(self.enter(par, l, y));
        }
        Ok(Next::Stepping)
    }

    /// Shows the step just taken (`y_prev` → `y`) to the recorder, as `rk4::run` would.
    fn rows(&mut self, l: usize, y: &State, y_prev: &State) -> Result<()> {
        let seg = self.segs[self.seg];
        let last = self.seg + 1 == self.segs.len();
        let (t0, t1) = (self.end_of(self.taken - 1), self.end_of(self.taken));
        let (y0, y1) = (lane_of(y_prev, l), lane_of(y, l));
        let coast = self.coast(y0[13]);
        let rec = &mut self.rec;
        match &self.burn {
            Some(sys) => {
                let (mut f0, mut f1) = ([0.0; N_BURN], [0.0; N_BURN]);
                sys.rhs(t0, &y0, &mut f0);
                sys.rhs(t1, &y1, &mut f1);
                shown_step(sys, t0, t1, &y0, &y1, &f0, &f1, |step| {
                    rec.observe(step, &seg, last, |y| sys.sample(y))
                })?;
            }
            None => {
                let sys = coast;
                let (y0, y1) = (coast_part(&y0), coast_part(&y1));
                let (mut f0, mut f1) = ([0.0; N_COAST], [0.0; N_COAST]);
                sys.rhs(t0, &y0, &mut f0);
                sys.rhs(t1, &y1, &mut f1);
                shown_step(&sys, t0, t1, &y0, &y1, &f0, &f1, |step| {
                    rec.observe(step, &seg, last, |y| sys.sample(y))
                })?;
            }
        }
        Ok(())
    }

    /// The run's output, as `Coupled::finish` gives it.
    pub fn finish(self, y: &State, l: usize) -> Result<Output> {
        self.rec.check_cancel(self.p.duration)?;
        let y = lane_of(y, l);
        Ok(Output {
            table: self.rec.table,
            method: self.p.integrator.method,
            stats: self.stats,
            wall_time: self.started.elapsed().as_secs_f64(),
            delta_v: y[17],
            delta_v_eci: Vector3::new(y[14], y[15], y[16]),
            impulse: self.impulse,
            propellant: self.p.mass - y[13],
            control: None,
            reentry: None,
        })
    }
}
