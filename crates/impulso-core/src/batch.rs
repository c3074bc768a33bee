//! Many problems at once, in parallel (Monte Carlo campaigns, comparisons).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::error::{catch_panic, Result};
use crate::propagate::{propagate, Control, Output};
use crate::spec::Problem;

/// Propagates every problem on the rayon pool; one result per problem, in order.
/// `on_done(n)` is called (from worker threads) each time a problem finishes, n = finished so far.
pub fn propagate_many(
    problems: &[Problem],
    cancel: Option<&AtomicBool>,
    on_done: &(dyn Fn(usize) + Sync),
) -> Vec<Result<Output>> {
    let finished = AtomicUsize::new(0);
    problems
        .par_iter()
        .map(|p| {
            let mut ctl = Control {
                cancel,
                progress: None,
            };
            let out = catch_panic(|| propagate(p, &mut ctl));
            on_done(finished.fetch_add(1, Ordering::Relaxed) + 1);
            out
        })
        .collect()
}
