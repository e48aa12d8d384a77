//! Two-parameter maps: every pair of the values of two sweeps (any two
//! numeric keys or Π groups, each on a linear or logarithmic scale), each
//! pair a full run giving the peaks and the MSE error, the points in one
//! list — the second parameter outer, the first inner — so that a grid is
//! sharded like a sweep (`study::shard`).

use serde::{Deserialize, Serialize};

use super::shard::Shard;
use super::sweep::{PointRuns, SweepSpec, check_whole, part, run_points, sweep_key};
use crate::dynamics::{ByMethod, Convergence, PeakErrors, RunSummary};
use crate::error::{Error, Result};
use crate::modal::check_scenario;
use crate::model::Scenario;
use crate::model::limits::MAX_POINTS;

/// The two axes of a map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GridSpec {
    /// The first parameter (the map's x axis, inner in the point order).
    pub x: SweepSpec,
    /// The second parameter (the y axis, outer).
    pub y: SweepSpec,
}

impl GridSpec {
    /// Every (x, y) pair: y outer, x inner, refused when the two keys are
    /// one or the pairs exceed the most points a sweep may have.
    pub fn pairs(&self) -> Result<Vec<(f64, f64)>> {
        if self.x.param == self.y.param {
            return Err(Error::invalid(
                part::PARAM2,
                &self.y.param,
                format!(
                    "a key other than the first one, {} (a map has two parameters)",
                    self.x.param
                ),
            ));
        }
        let xs = self.x.values()?;
        let ys = self.y.values().map_err(|e| {
            e.renamed(|f| {
                use super::sweep::part as one;
                match f {
                    one::POINTS => Some(part::POINTS2.into()),
                    one::FROM => Some(part::FROM2.into()),
                    one::TO => Some(part::TO2.into()),
                    _ => None,
                }
            })
        })?;
        if xs.len() * ys.len() > MAX_POINTS {
            return Err(Error::invalid(
                part::POINTS2,
                self.y.points,
                format!(
                    "at most {MAX_POINTS} points in all: {} × {} is {}",
                    xs.len(),
                    ys.len(),
                    xs.len() * ys.len()
                ),
            ));
        }
        Ok(ys
            .iter()
            .flat_map(|&y| xs.iter().map(move |&x| (x, y)))
            .collect())
    }
}

/// One point of a map (the JSON contract of a two-parameter sweep, docs/CLI.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GridPoint {
    /// The first parameter's value.
    pub value: f64,
    /// The second parameter's value.
    pub value2: f64,
    /// The run fields of each method (`exact`, `mse`, flattened into the point).
    #[serde(flatten)]
    pub runs: ByMethod<RunSummary>,
    /// (MSE − exact)/exact of each peak, signed (negative: MSE is low);
    /// present when both methods ran.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mse_error: Option<PeakErrors>,
    /// How converged the point's peaks are (the `run` JSON's object).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub convergence: Option<Convergence>,
}

/// A map, or one part of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PeakGrid {
    /// The first key.
    pub param: String,
    /// The second key.
    pub param2: String,
    /// The points, second parameter outer.
    pub points: Vec<GridPoint>,
}

/// (MSE − exact)/exact, signed, of every peak.
pub fn mse_error(exact: &RunSummary, mse: &RunSummary) -> PeakErrors {
    let e = |x: f64, m: f64| (m - x) / x;
    PeakErrors {
        beam_displacement_peak: e(exact.beam_displacement_peak, mse.beam_displacement_peak),
        contact_displacement_peak: e(
            exact.contact_displacement_peak,
            mse.contact_displacement_peak,
        ),
        midspan_displacement_peak: e(
            exact.midspan_displacement_peak,
            mse.midspan_displacement_peak,
        ),
        oscillator_acceleration_peak: exact
            .oscillator_acceleration_peak
            .zip(mse.oscillator_acceleration_peak)
            .map(|(x, m)| e(x, m)),
    }
}

/// Run the points of one part of the map: each point's scenario is the base
/// with the first key set, then the second (the order matters only for keys
/// that move each other, such as pi1 and pi6).
pub fn grid_peaks(
    base: &Scenario,
    spec: &GridSpec,
    shard: Shard,
    how: PointRuns,
) -> Result<PeakGrid> {
    let kx = sweep_key(base, &spec.x.param)?;
    let ky = sweep_key(base, &spec.y.param)
        .map_err(|e| e.renamed(|f| (f == part::PARAM).then(|| part::PARAM2.into())))?;
    check_whole(&kx, &spec.x, [part::FROM, part::TO, part::POINTS])?;
    check_whole(&ky, &spec.y, [part::FROM2, part::TO2, part::POINTS2])?;
    let pairs = shard.select(&spec.pairs()?);
    let scenarios = pairs
        .iter()
        .map(|&(x, y)| {
            let mut s = base.clone();
            kx.set_number(&mut s, x)?;
            ky.set_number(&mut s, y)?;
            check_scenario(&s)?;
            Ok(s)
        })
        .collect::<Result<Vec<_>>>()?;
    let xs: Vec<f64> = pairs.iter().map(|p| p.0).collect();
    let runs = run_points(&scenarios, &xs, how)?;
    let points = runs
        .into_iter()
        .zip(&pairs)
        .map(|(p, &(x, y))| GridPoint {
            value: x,
            value2: y,
            mse_error: p
                .runs
                .exact
                .as_ref()
                .zip(p.runs.mse.as_ref())
                .map(|(e, m)| mse_error(e, m)),
            runs: p.runs,
            convergence: p.convergence,
        })
        .collect();
    Ok(PeakGrid {
        param: spec.x.param.clone(),
        param2: spec.y.param.clone(),
        points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(param: &str, from: f64, to: f64, points: usize, log: bool) -> SweepSpec {
        SweepSpec::new(param, (from, to), points, log)
    }

    #[test]
    fn pairs_run_the_second_axis_outer() {
        let g = GridSpec {
            x: spec("pi9", 1e-3, 1e-1, 3, true),
            y: spec("pi7", 1.0, 2.0, 2, false),
        };
        let p = g.pairs().unwrap();
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], (1e-3, 1.0));
        assert_eq!(p[2], (1e-1, 1.0));
        assert_eq!(p[3], (1e-3, 2.0));
        assert!((p[1].0 - 1e-2).abs() < 1e-15);
        let same = GridSpec {
            x: spec("pi9", 1e-3, 1e-1, 3, true),
            y: spec("pi9", 1.0, 2.0, 2, false),
        };
        assert!(
            same.pairs()
                .unwrap_err()
                .to_string()
                .starts_with(part::PARAM2)
        );
        let big = GridSpec {
            x: spec("pi9", 1e-3, 1e-1, 200, true),
            y: spec("pi7", 1.0, 2.0, 200, false),
        };
        let e = big.pairs().unwrap_err().to_string();
        assert!(e.starts_with(part::POINTS2) && e.contains("40000"), "{e}");
    }

    #[test]
    fn the_mse_error_is_signed_and_relative_to_exact() {
        let mut exact = RunSummary::empty();
        exact.beam_displacement_peak = 2.0;
        exact.contact_displacement_peak = 4.0;
        exact.midspan_displacement_peak = 1.0;
        exact.oscillator_acceleration_peak = Some(10.0);
        let mut mse = exact;
        mse.beam_displacement_peak = 1.5;
        mse.contact_displacement_peak = 5.0;
        mse.oscillator_acceleration_peak = Some(8.0);
        let e = mse_error(&exact, &mse);
        assert_eq!(e.beam_displacement_peak, -0.25);
        assert_eq!(e.contact_displacement_peak, 0.25);
        assert_eq!(e.midspan_displacement_peak, 0.0);
        assert_eq!(e.oscillator_acceleration_peak, Some(-0.2));
    }
}
