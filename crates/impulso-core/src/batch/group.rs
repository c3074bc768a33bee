//! A group of problems of one kind (field, gravity-gradient switch) run eight at a time: the
//! lanes step together, each with its own step size, until the first lane needs attention (a
//! segment's end or a row), which is then seen to while the others wait. A lane whose
//! problem ends takes the next problem of the group, so that the lanes stay full.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::dynamics::coupled::N_BURN;
use crate::error::{Error, Result};
use crate::integrators::POLL_STEPS;
use crate::propagate::{Control, Output};
use crate::spec::Problem;

use super::lane::{FieldOf, Lane, Next};
use super::lanes::{advance, Params, State, Turns, LANES};

/// Where a group's results go: `(index in the group, result)`, once per problem.
pub type Done<'d> = dyn FnMut(usize, Result<Output>) + 'd;

/// An idle lane's state: a circular orbit of the unit field, at rest in attitude (it does not
/// move: its step is 0).
fn park(y: &mut State, l: usize) {
    let mut s = [0.0; N_BURN];
    s[0] = 1.0;
    s[4] = 1.0;
    s[6] = 1.0;
    s[13] = 1.0;
    for n in 0..N_BURN {
        y[n][l] = s[n];
    }
}

struct Group<'p, 'c, 'a, G: FieldOf, const GG: bool> {
    problems: &'p [&'p Problem],
    queue: std::iter::Enumerate<std::slice::IterMut<'c, Control<'a>>>,
    cancel: Option<&'a AtomicBool>,
    par: Params,
    y: State,
    /// The state before the last step, for rows inside it.
    y_prev: State,
    lanes: [Option<Lane<'p, 'c, 'a, G, GG>>; LANES],
}

impl<'p, 'c, 'a, G: FieldOf, const GG: bool> Group<'p, 'c, 'a, G, GG> {
    /// Fills lane `l` with the next problem that needs stepping (finishing those that do not).
    fn fill(&mut self, l: usize, done: &mut Done) {
        self.lanes[l] = None;
        for (k, ctl) in self.queue.by_ref() {
            let p = self.problems[k];
            match Lane::load(k, p, ctl, &mut self.par, l, &mut self.y) {
                Ok((lane, Next::Stepping)) => {
                    self.lanes[l] = Some(lane);
                    return;
                }
                Ok((lane, Next::Done)) => done(k, lane.finish(&self.y, l)),
                Ok((_, Next::Fallback)) | Err(_) => done(k, super::scalar(p, self.cancel)),
            }
        }
        self.par.set_segment::<G, GG>(l, None, 0.0);
        park(&mut self.y, l);
    }

    fn run(&mut self, done: &mut Done) {
        for l in 0..LANES {
            self.fill(l, done);
        }
        loop {
            let mut run = u64::from(POLL_STEPS);
            let (mut any, mut firing) = (false, false);
            for lane in self.lanes.iter().flatten() {
                any = true;
                run = run.min(lane.until());
                firing |= lane.firing();
            }
            if !any {
                return;
            }
            let mut ok = [true; LANES];
            let mut turns = Turns::none();
            let Group { par, y, y_prev, .. } = self;
            let run_n = run as usize;
            if self.lanes.iter().flatten().any(|lane| lane.row_in(run)) {
                advance::<G, GG>(firing, par, y, run_n - 1, &mut ok, &mut turns, 0);
                *y_prev = *y;
                advance::<G, GG>(firing, par, y, 1, &mut ok, &mut turns, run_n - 1);
            } else {
                advance::<G, GG>(firing, par, y, run_n, &mut ok, &mut turns, 0);
            }
            // By index, not by iterator: the body refills lane `l` through `self.fill`, which
            // borrows the whole group.
            #[allow(clippy::needless_range_loop)]
            for l in 0..LANES {
                let Some(lane) = self.lanes[l].as_mut() else {
                    continue;
                };
                if turns.first[l].is_finite() {
                    lane.turned(turns.first[l] as u64, turns.rate_sq[l]);
                }
                lane.stepped(run);
                let next = if !ok[l] {
                    Ok(Next::Fallback)
                } else if lane.until() == 0 {
                    lane.event(&mut self.par, l, &self.y, &self.y_prev)
                } else {
                    continue;
                };
                let Some(lane) = self.lanes[l].take() else {
                    continue;
                };
                let k = lane.index;
                match next {
                    Ok(Next::Stepping) => {
                        self.lanes[l] = Some(lane);
                        continue;
                    }
                    Ok(Next::Done) => done(k, lane.finish(&self.y, l)),
                    Ok(Next::Fallback) => {
                        drop(lane);
                        done(k, super::scalar(self.problems[k], self.cancel));
                    }
                    Err(e) => done(k, Err(e)),
                }
                self.fill(l, done);
            }
            if self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                for lane in self.lanes.iter_mut().filter_map(Option::take) {
                    done(lane.index, Err(Error::Cancelled { t: lane.time() }));
                }
                for (k, _) in self.queue.by_ref() {
                    done(k, Err(Error::Cancelled { t: 0.0 }));
                }
                return;
            }
        }
    }
}

/// Runs `problems` (all eligible, of the kind `G`, `GG`), calling `done` once for each.
pub fn run<G: FieldOf, const GG: bool>(
    problems: &[&Problem],
    cancel: Option<&AtomicBool>,
    done: &mut Done,
) {
    let mut controls: Vec<Control> = problems
        .iter()
        .map(|_| Control {
            cancel,
            progress: None,
        })
        .collect();
    let mut group = Group::<G, GG> {
        problems,
        queue: controls.iter_mut().enumerate(),
        cancel,
        par: Params::idle(),
        y: [[0.0; LANES]; N_BURN],
        y_prev: [[0.0; LANES]; N_BURN],
        lanes: std::array::from_fn(|_| None),
    };
    for l in 0..LANES {
        park(&mut group.y, l);
    }
    group.run(done);
}
