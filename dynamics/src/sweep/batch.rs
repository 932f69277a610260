//! The sweep's ideal-model runs integrated [`LANES`] at a time.
//!
//! Each lane is one sample's error-controlled run ([`AdaptiveRun`]), with its own time, step
//! and step-size control; the lanes advance together, one RKMK 5(4) attempt per round
//! ([`rkmk45_steps`]), and at each of the seven stages the tracking law is evaluated for all
//! lanes at once, by the generic law over [`Lanes`] (`Tracker::wrench` on packed states). The
//! desired trajectory, the plant and the integrator's exp run lane by lane. A lane whose run
//! ends takes the next sample, so the lanes stay busy until the samples run out.
//!
//! Every lane computes exactly what the sample computes alone: the same operations in the same
//! order (the law over `Lanes<f64, L>` is, lane by lane, the law over `f64`), so the rows do not
//! depend on which samples share a batch, on the order they are taken in, or on the number of
//! threads (tested: the rows equal [`SweepSpec::sample`]'s byte for byte).

use super::{Judge, SweepRow, SweepSpec};
use crate::controller::SE3Tracker;
use crate::integrator::{PhaseFlows, rkmk45_steps};
use crate::model::Plant;
use crate::scenario::{Method, Run};
use crate::sim::AdaptiveRun;
use crate::trajectory::Trajectory;
use kirchhoff_lie::{Lanes, Momentum, Pack, SE3, SE3Cotangent, Twist};

/// The number of runs side by side. Four `f64` lanes measured fastest on x86-64 (the
/// `sweep` benchmark of `kirchhoff-dynamics` compares them with one run at a time).
pub const LANES: usize = 4;

/// One sample's run in a lane.
struct Lane {
    /// Its position in the rows returned.
    position: usize,
    row: SweepRow,
    run: Run,
    judge: Judge,
    state: AdaptiveRun<SE3<f64>, 6>,
}

/// The closed loops of the lanes: [`ClosedLoop::rates`](crate::sim::ClosedLoop) of each, with
/// the law for all of them at once.
struct Batch<'a, const L: usize> {
    runs: [&'a Run; L],
    /// The lanes' trackers, packed.
    tracker: &'a SE3Tracker<Lanes<f64, L>>,
}

impl<const L: usize> PhaseFlows<SE3<f64>, 6, L> for Batch<'_, L> {
    #[inline(always)]
    fn rates(
        &self,
        t: &[f64; L],
        x: &[SE3Cotangent<f64>; L],
    ) -> [(Twist<f64, 6>, Momentum<f64, 6>); L] {
        let d = core::array::from_fn(|l| self.runs[l].helix.desired(t[l]));
        let w = self.tracker.wrench(&Pack::pack(x), &Pack::pack(&d));
        core::array::from_fn(|l| self.runs[l].plant.rates(&x[l], &Pack::unpack(&w, l)))
    }
}

impl SweepSpec {
    /// The rows of the samples `indices`, in that order: [`sample`](Self::sample) of each,
    /// byte for byte. `done` is called as each row completes (for a progress bar).
    ///
    /// The ideal model's error-controlled runs (the default) are integrated [`LANES`] at a
    /// time, the tracking law evaluated for all lanes at once over [`Lanes`] (see the
    /// module's source, `sweep/batch.rs`); runs of the realistic vehicle and fixed-step runs
    /// one at a time.
    ///
    /// ```
    /// use kirchhoff_dynamics::sweep::SweepSpec;
    ///
    /// let spec = SweepSpec { samples: 6, horizon: 1.0, ..SweepSpec::default() };
    /// let rows = spec.rows(&[0, 1, 2, 3, 4, 5], || {});
    /// assert_eq!(rows[4], spec.sample(4));
    /// ```
    pub fn rows(&self, indices: &[usize], mut done: impl FnMut()) -> Vec<SweepRow> {
        if self.realistic || self.method != Method::Rkmk45 {
            return indices
                .iter()
                .map(|&i| {
                    let r = self.sample(i);
                    done();
                    r
                })
                .collect();
        }
        let mut rows: Vec<Option<SweepRow>> = vec![None; indices.len()];
        let mut next = 0;
        let mut lanes: [Option<Lane>; LANES] = Default::default();
        let mut tracker: Option<SE3Tracker<Lanes<f64, LANES>>> = None;
        loop {
            // fill the free lanes; a run that cannot start is a row at once
            for slot in lanes.iter_mut() {
                while slot.is_none() && next < indices.len() {
                    match self.start(next, indices[next]) {
                        Ok(lane) => *slot = Some(lane),
                        Err(row) => {
                            rows[next] = Some(row);
                            done();
                        }
                    }
                    next += 1;
                    tracker = None;
                }
            }
            // runs at their horizon give their rows and free their lanes
            let mut freed = false;
            for slot in lanes.iter_mut() {
                if slot.as_ref().is_some_and(|l| l.state.attempt().is_none())
                    && let Some(lane) = slot.take()
                {
                    finish(lane, Ok(()), &mut rows, &mut done);
                    freed = true;
                }
            }
            if freed {
                continue;
            }
            let Some(first) = lanes.iter().flatten().next() else {
                break;
            };
            // a free lane repeats the first busy one (its result is dropped)
            let runs: [&Run; LANES] =
                core::array::from_fn(|l| &lanes[l].as_ref().unwrap_or(first).run);
            let attempts = core::array::from_fn(|l| {
                let lane = lanes[l].as_ref().unwrap_or(first);
                lane.state.attempt()
            });
            // every busy lane has a step to try (those at the horizon were freed above)
            let Some(pad) = first.state.attempt() else {
                break;
            };
            let attempts: [_; LANES] = attempts.map(|a| a.unwrap_or(pad));
            let packed = tracker.get_or_insert_with(|| Pack::pack(&runs.map(|r| r.tracker)));
            let dense = rkmk45_steps(
                &Batch {
                    runs,
                    tracker: packed,
                },
                &attempts.map(|a| a.t),
                &attempts.map(|a| a.x),
                &attempts.map(|a| a.step),
            );
            for (l, slot) in lanes.iter_mut().enumerate() {
                let Some(lane) = slot else { continue };
                let cl = lane.run.closed_loop();
                let judge = &mut lane.judge;
                let out = lane
                    .state
                    .advance(&cl, &attempts[l], &dense[l], &mut |s| judge.push(s));
                if let Err(e) = out
                    && let Some(lane) = slot.take()
                {
                    finish(lane, Err(e), &mut rows, &mut done);
                    tracker = None;
                }
            }
        }
        rows.into_iter().flatten().collect()
    }

    /// Sample `index`'s lane at `t = 0`, or its row if the run cannot start.
    fn start(&self, position: usize, index: usize) -> Result<Lane, SweepRow> {
        let mut row = self.variation(index);
        let run = match self.ideal_run(&row) {
            Ok(run) => run,
            Err(e) => {
                row.failure = Some(e);
                return Err(row);
            }
        };
        let mut judge = self.judge();
        let Some(settings) = run.adaptive else {
            // not reached: the spec's method is rkmk45
            return Err(self.sample(index));
        };
        match AdaptiveRun::start(&run.closed_loop(), run.x0, &settings, &mut |s| {
            judge.push(s)
        }) {
            Ok(state) => Ok(Lane {
                position,
                row,
                run,
                judge,
                state,
            }),
            Err(e) => {
                if let Err(e) = judge.finish(&mut row, Err(e)) {
                    row.failure = Some(e);
                }
                Err(row)
            }
        }
    }
}

/// A lane's row, from its run's outcome.
fn finish(
    mut lane: Lane,
    out: Result<(), crate::sim::IntegrationError>,
    rows: &mut [Option<SweepRow>],
    done: &mut impl FnMut(),
) {
    if let Err(e) = lane.judge.finish(&mut lane.row, out) {
        lane.row.failure = Some(e);
    }
    rows[lane.position] = Some(lane.row);
    done();
}
