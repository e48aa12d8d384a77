//! Parameter sweeps: any numeric key or Π group over a linear or logarithmic
//! range, each point a full run (peaks) or a mode table (modes), points run in
//! parallel.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::dynamics::{
    ByMethod, Control, Convergence, Methods, RunOptions, RunSummary, check_scheme_size, check_work,
    plan_grid, run_scenario, work_steps,
};
use crate::error::{Error, Limit, Result};
use crate::modal::{ModeRow, check_scenario, mode_rows};
use crate::model::limits::{MAX_MODE_SWEEP_CELLS, MAX_POINTS};
use crate::model::{Key, Scenario};

use super::shard::Shard;

pub use crate::model::limits::DEFAULT_MAX_SWEEP_STEPS;

/// The names a sweep's own errors give its parts, and a map's its second
/// axis (a front end renames them to its flags or controls): the swept key,
/// its first and last values and its number of points.
#[allow(missing_docs)]
pub mod part {
    pub const PARAM: &str = "sweep.param";
    pub const FROM: &str = "sweep.from";
    pub const TO: &str = "sweep.to";
    pub const POINTS: &str = "sweep.points";
    pub const PARAM2: &str = "grid.param2";
    pub const FROM2: &str = "grid.from2";
    pub const TO2: &str = "grid.to2";
    pub const POINTS2: &str = "grid.points2";
}

/// What to sweep and over which values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepSpec {
    /// A numeric key or `pi1` … `pi9`.
    pub param: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of points (≥ 1; 1 gives `from` alone).
    pub points: usize,
    /// Logarithmic spacing (both ends > 0).
    pub log: bool,
}

impl SweepSpec {
    /// `points` values of `param` from `from` to `to`, log-spaced if `log`.
    pub fn new(param: &str, (from, to): (f64, f64), points: usize, log: bool) -> SweepSpec {
        SweepSpec {
            param: param.into(),
            from,
            to,
            points,
            log,
        }
    }

    /// The values of `param` from `from` to `to` (a convenience for fixed ranges).
    pub fn range(
        param: &str,
        (from, to): (f64, f64),
        points: usize,
        log: bool,
    ) -> Result<Vec<f64>> {
        SweepSpec::new(param, (from, to), points, log).values()
    }

    /// The swept values, refusing an empty, non-finite or non-positive-log range.
    pub fn values(&self) -> Result<Vec<f64>> {
        for (name, v) in [(part::FROM, self.from), (part::TO, self.to)] {
            if !v.is_finite() {
                return Err(Error::invalid(name, v, "a finite number"));
            }
        }
        if self.points == 0 || self.points > MAX_POINTS {
            return Err(Error::invalid(
                part::POINTS,
                self.points,
                format!("a whole number from 1 to {MAX_POINTS}"),
            ));
        }
        if self.log && (self.from <= 0.0 || self.to <= 0.0) {
            return Err(Error::invalid(
                if self.from <= 0.0 {
                    part::FROM
                } else {
                    part::TO
                },
                if self.from <= 0.0 { self.from } else { self.to },
                "a number > 0 on a logarithmic scale",
            ));
        }
        let n = self.points;
        Ok((0..n)
            .map(|i| {
                // The ends are the numbers given, not exp(ln(·)) of them.
                if i == 0 {
                    return self.from;
                }
                if i == n - 1 {
                    return self.to;
                }
                let f = i as f64 / (n - 1) as f64;
                if self.log {
                    (self.from.ln() + f * (self.to.ln() - self.from.ln())).exp()
                } else {
                    self.from + f * (self.to - self.from)
                }
            })
            .collect())
    }
}

/// The swept key: a numeric field or a Π group.
pub fn sweep_key(base: &Scenario, param: &str) -> Result<Key> {
    let refuse = || {
        Error::invalid(
            part::PARAM,
            param,
            "a numeric key: a preset path (`show` lists them) or pi1 … pi9",
        )
    };
    let key = Key::parse(param).map_err(|_| refuse())?;
    if !key.is_numeric() || key.number(base).is_err() {
        return Err(refuse());
    }
    Ok(key)
}

/// One point of a peaks sweep (`sweep` JSON contract).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PeakPoint {
    /// The swept value.
    pub value: f64,
    /// The run fields of each method (`exact`, `mse`, flattened into the point).
    #[serde(flatten)]
    pub runs: ByMethod<RunSummary>,
    /// How converged the point's peaks are (the `run` JSON's object).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub convergence: Option<Convergence>,
}

/// A sweep of one key: its points in order (`sweep` JSON contract).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sweep<P> {
    /// The swept key.
    pub param: String,
    /// The points in order.
    pub points: Vec<P>,
}

/// A peaks sweep.
pub type PeakSweep = Sweep<PeakPoint>;

/// One point of a modes sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModePoint {
    /// The swept value.
    pub value: f64,
    /// The mode table at that value.
    pub modes: Vec<ModeRow>,
}

/// A modes sweep.
pub type ModeSweep = Sweep<ModePoint>;

/// Progress and cancellation for a sweep.
#[derive(Clone, Copy, Default)]
pub struct SweepControl<'a> {
    /// Set to stop the sweep.
    pub cancel: Option<&'a AtomicBool>,
    /// Called with (points done, points in all) as points finish.
    pub progress: Option<&'a (dyn Fn(usize, usize) + Sync)>,
}

/// The scenarios of a sweep, each validated, with the key applied by `apply`.
pub fn scenarios_for(
    base: &Scenario,
    values: &[f64],
    apply: &(dyn Fn(&mut Scenario, f64) -> Result<()> + Sync),
) -> Result<Vec<Scenario>> {
    values
        .iter()
        .map(|&v| {
            let mut s = base.clone();
            apply(&mut s, v)?;
            check_scenario(&s)?;
            Ok(s)
        })
        .collect()
}

/// Refuse a sweep whose points together need more than `max_total` steps.
fn check_sweep_budget(
    scenarios: &[Scenario],
    methods: Methods,
    options: &RunOptions,
    max_total: usize,
) -> Result<()> {
    let mut total = 0.0f64;
    for s in scenarios {
        check_scheme_size(s, options.scheme)?;
        let grid = plan_grid(s, options)?;
        check_work(s, options.scheme, grid.steps(), options.max_steps)?;
        total += work_steps(s, options.scheme, grid.steps()) * methods.list().len() as f64;
    }
    if total > max_total as f64 {
        return Err(Error::Budget {
            limit: Limit::SweepSteps,
            what: "sweep time steps".into(),
            needed: format!("{total:.0}"),
            cap: max_total.to_string(),
        });
    }
    Ok(())
}

/// How every point of a sweep or a map is run.
#[derive(Clone, Copy)]
pub struct PointRuns<'a> {
    /// Exact, MSE or both.
    pub methods: Methods,
    /// Each point's run options.
    pub options: &'a RunOptions,
    /// The step budget over all the points.
    pub max_total_steps: usize,
    /// Progress and cancellation.
    pub control: SweepControl<'a>,
}

impl<'a> PointRuns<'a> {
    /// Both methods, with `options`, a budget of `max_total_steps` and
    /// `control`.
    pub fn both(
        options: &'a RunOptions,
        max_total_steps: usize,
        control: SweepControl<'a>,
    ) -> Self {
        PointRuns {
            methods: Methods::Both,
            options,
            max_total_steps,
            control,
        }
    }

    /// `methods` with `options`, no step budget, no progress or cancel.
    pub fn unbudgeted(methods: Methods, options: &'a RunOptions) -> Self {
        PointRuns {
            methods,
            options,
            max_total_steps: usize::MAX,
            control: SweepControl::default(),
        }
    }
}

/// Run every scenario (in parallel) and collect the peaks.
pub fn run_points(
    scenarios: &[Scenario],
    values: &[f64],
    how: PointRuns,
) -> Result<Vec<PeakPoint>> {
    let PointRuns {
        methods,
        options,
        max_total_steps,
        control,
    } = how;
    check_sweep_budget(scenarios, methods, options, max_total_steps)?;
    // A point reports its peaks, not the static deflection.
    let options = &RunOptions {
        static_deflection: false,
        ..*options
    };
    let done = AtomicUsize::new(0);
    let total = scenarios.len();
    scenarios
        .par_iter()
        .zip(values.par_iter())
        .map(|(s, &value)| {
            if control.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(Error::Cancelled);
            }
            let run = run_scenario(
                s,
                methods,
                options,
                Control {
                    cancel: control.cancel,
                    progress: None,
                },
            )?;
            let n = done.fetch_add(1, Ordering::Relaxed) + 1;
            if let Some(p) = control.progress {
                p(n, total);
            }
            Ok(PeakPoint {
                value,
                runs: ByMethod {
                    exact: run.report.exact,
                    mse: run.report.mse,
                },
                convergence: run.report.convergence,
            })
        })
        .collect()
}

/// A whole-number key (`analysis.modes`) is swept over whole numbers only:
/// refuse a definition that gives any other value, naming the end that is
/// not whole, or `points` when the spacing is not (`names`: the flags of
/// from, to and points).
pub fn check_whole(key: &Key, spec: &SweepSpec, names: [&str; 3]) -> Result<()> {
    let Key::Field(f) = key else {
        return Ok(());
    };
    if !f.field.is_count() {
        return Ok(());
    }
    let values = spec.values()?;
    let Some(bad) = values.iter().copied().find(|v| v.fract() != 0.0) else {
        return Ok(());
    };
    let allowed = format!(
        "a sweep of {} (a whole number) takes whole values only, here {bad} among them: whole ends, and points that step by whole numbers (e.g. from 1 to 5 in 5 points, linear)",
        spec.param
    );
    Err(if spec.from.fract() != 0.0 {
        Error::invalid(names[0], spec.from, allowed)
    } else if spec.to.fract() != 0.0 {
        Error::invalid(names[1], spec.to, allowed)
    } else {
        Error::invalid(names[2], spec.points, allowed)
    })
}

/// Sweep `spec.param` and run each point.
pub fn sweep_peaks(base: &Scenario, spec: &SweepSpec, how: PointRuns) -> Result<PeakSweep> {
    sweep_peaks_shard(base, spec, Shard::WHOLE, how)
}

/// Run the points of one part of the sweep (`study::shard`): each point is
/// the scenario the whole sweep would build for it, run the same way, so
/// its numbers are the whole sweep's bit for bit. The step budget counts
/// this part's points.
pub fn sweep_peaks_shard(
    base: &Scenario,
    spec: &SweepSpec,
    shard: Shard,
    how: PointRuns,
) -> Result<PeakSweep> {
    let key = sweep_key(base, &spec.param)?;
    check_whole(&key, spec, [part::FROM, part::TO, part::POINTS])?;
    let values = shard.select(&spec.values()?);
    let scenarios = scenarios_for(base, &values, &|s, v| key.set_number(s, v))?;
    Ok(PeakSweep {
        param: spec.param.clone(),
        points: run_points(&scenarios, &values, how)?,
    })
}

/// Sweep `spec.param` and tabulate the modes at each point.
pub fn sweep_modes(base: &Scenario, spec: &SweepSpec) -> Result<ModeSweep> {
    sweep_modes_shard(base, spec, Shard::WHOLE)
}

/// Tabulate the modes at the points of one part of the sweep.
pub fn sweep_modes_shard(base: &Scenario, spec: &SweepSpec, shard: Shard) -> Result<ModeSweep> {
    let key = sweep_key(base, &spec.param)?;
    check_whole(&key, spec, [part::FROM, part::TO, part::POINTS])?;
    let values = shard.select(&spec.values()?);
    let scenarios = scenarios_for(base, &values, &|s, v| key.set_number(s, v))?;
    let cells: usize = scenarios.iter().map(|s| s.analysis.modes).sum();
    if cells > MAX_MODE_SWEEP_CELLS {
        return Err(Error::Budget {
            limit: Limit::ModeSweepCells,
            what: "modes sweep (points × modes)".into(),
            needed: cells.to_string(),
            cap: MAX_MODE_SWEEP_CELLS.to_string(),
        });
    }
    let points = scenarios
        .par_iter()
        .zip(values.par_iter())
        .map(|(s, &value)| ModePoint {
            value,
            modes: mode_rows(s),
        })
        .collect();
    Ok(ModeSweep {
        param: spec.param.clone(),
        points,
    })
}
