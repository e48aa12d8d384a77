//! What each lane computes, by library calls only, and the plain data it
//! hands back for drawing. Everything here runs on a worker thread.

use crate::dynamics::{Control, Methods, RunOptions, RunSummary, plan_grid, run_scenario};
use crate::error::{Error, Result};
use crate::modal::{ModalBasis, ModeRow, mode_table};
use crate::model::pi::set_pi;
use crate::model::set::get_number;
use crate::model::{Boundary, PiGroups, Scenario};
use crate::study::DEFAULT_MAX_SWEEP_STEPS;
use crate::study::charts::{Variant, modal_panels, mode_shapes, peak_panels};
use crate::study::paper::ranges;
use crate::study::sweep::{PeakPoint, SweepControl, SweepSpec, set_number};

use super::worker::JobContext;

/// Modes shown on the Modes and Frequencies tabs.
pub const SHOWN_MODES: usize = 6;
/// Most points of a time-history curve handed to the charts.
const MAX_TRACE_POINTS: usize = 2000;
/// Instants of the deflected rail kept for scrubbing.
const MAX_FRAMES: usize = 161;
/// Points along the span of the deflected rail.
const RAIL_POINTS: usize = 101;

/// The four lanes of background work.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lane {
    /// Mode shapes and the mode table.
    Modes = 0,
    /// Frequencies against Π1 and Π9.
    Frequencies = 1,
    /// Exact and MSE runs with histories.
    Response = 2,
    /// Peak sweeps.
    Peaks = 3,
}

impl Lane {
    /// Every lane, in index order.
    pub const ALL: [Lane; 4] = [Lane::Modes, Lane::Frequencies, Lane::Response, Lane::Peaks];
    /// Thread names of the lanes.
    pub const NAMES: [&'static str; 4] = ["modes", "frequencies", "response", "peaks"];

    /// The lane of an index from a report.
    pub fn from_index(index: usize) -> Option<Lane> {
        Lane::ALL.get(index).copied()
    }
}

/// A lane's result.
#[derive(Debug, Clone)]
pub enum Output {
    /// The Modes tab's data.
    Modes(ModesData),
    /// The Frequencies tab's data.
    Frequencies(FrequenciesData),
    /// The Response tab's data.
    Response(Box<ResponseData>),
    /// The Peaks tab's data.
    Peaks(PeaksData),
}

/// Points of a curve.
pub type Points = Vec<(f64, f64)>;

/// Mode shapes of two boundaries and the mode table of the current one.
#[derive(Debug, Clone)]
pub struct ModesData {
    /// The scenario's boundary.
    pub boundary: Boundary,
    /// The other classic one, overlaid.
    pub other: Boundary,
    /// φ_i·sqrt(ρA L) against x/L, per mode: (current boundary, other boundary).
    pub shapes: Vec<(Points, Points)>,
    /// ω, ω̃ and ζ̃ of every mode of the scenario.
    pub table: Vec<ModeRow>,
}

/// Curves of one quantity against one parameter, one per mode.
#[derive(Debug, Clone)]
pub struct ModalSweep {
    /// One curve per mode.
    pub curves: Vec<Points>,
    /// The current scenario's point on each curve.
    pub markers: Points,
}

/// The Frequencies tab's curves.
#[derive(Debug, Clone)]
pub struct FrequenciesData {
    /// The boundary the curves are for.
    pub boundary: Boundary,
    /// The scenario's Π1.
    pub pi1: f64,
    /// ω_i T0 against Π1.
    pub omega_pi1: ModalSweep,
    /// ω̃_i T0 against Π1.
    pub mse_omega_pi1: ModalSweep,
    /// The scenario's Π9 (0 without a Maxwell branch).
    pub pi9: f64,
    /// ω̃_i T0 and ζ̃_i against Π9, or why there are none.
    pub pi9_sweeps: std::result::Result<(ModalSweep, ModalSweep), String>,
}

/// One frame of the deflected rail.
#[derive(Debug, Clone)]
pub struct RailFrame {
    /// t, s.
    pub time: f64,
    /// Lead vehicle position, m.
    pub position: f64,
    /// u(x) along the span, exact, m.
    pub exact: Vec<f64>,
    /// u(x) along the span, MSE, m.
    pub mse: Vec<f64>,
}

/// The Response tab's data: peaks, histories and rail frames.
#[derive(Debug, Clone)]
pub struct ResponseData {
    /// Span, m.
    pub length: f64,
    /// End of the window, s.
    pub duration: f64,
    /// Whether the lead vehicle is an oscillator (has an acceleration).
    pub oscillator: bool,
    /// Exact peaks.
    pub exact: RunSummary,
    /// MSE peaks.
    pub mse: RunSummary,
    /// u(x_v(t), t), exact and MSE, m against s.
    pub contact: (Points, Points),
    /// Absolute acceleration of the mass, exact and MSE, m/s² against s.
    pub acceleration: (Points, Points),
    /// Abscissae of the rail frames, m.
    pub rail_x: Vec<f64>,
    /// How far behind the lead vehicle each trailing one is, m.
    pub offsets: Vec<f64>,
    /// Rail frames evenly spread over the window.
    pub frames: Vec<RailFrame>,
    /// Why there are no histories, when there are none.
    pub note: Option<String>,
}

/// A parameter the Peaks tab sweeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepParam {
    /// Number of modes m (the paper's Fig. 6).
    Modes,
    /// Π3 = m_v/M0 (Fig. 7).
    Pi3,
    /// Π4 = ω_v T0 (Fig. 8).
    Pi4,
    /// Π7 = K0 L0 T0²/M0, K1/K0 held (Fig. 9).
    Pi7,
    /// Π9 = τ1/T0, log axis (Fig. 10).
    Pi9,
}

impl SweepParam {
    /// In the order the selector shows them.
    pub const ALL: [SweepParam; 5] = [
        SweepParam::Modes,
        SweepParam::Pi3,
        SweepParam::Pi4,
        SweepParam::Pi7,
        SweepParam::Pi9,
    ];

    /// Its short name in the selector.
    pub fn short(self) -> &'static str {
        match self {
            SweepParam::Modes => "modes",
            SweepParam::Pi3 => "Π3",
            SweepParam::Pi4 => "Π4",
            SweepParam::Pi7 => "Π7",
            SweepParam::Pi9 => "Π9",
        }
    }

    /// What it is, for the x axis.
    pub fn label(self) -> &'static str {
        match self {
            SweepParam::Modes => "m, modes retained",
            SweepParam::Pi3 => "Π3 = m_v/M0",
            SweepParam::Pi4 => "Π4 = ω_v T0",
            SweepParam::Pi7 => "Π7 = K0 L0 T0²/M0 (K1/K0 held)",
            SweepParam::Pi9 => "Π9 = τ1/T0",
        }
    }

    /// Swept on a log axis.
    pub fn log(self) -> bool {
        self == SweepParam::Pi9
    }

    /// The paper's range for it.
    pub fn values(self) -> Result<Vec<f64>> {
        let spec = SweepSpec::range;
        match self {
            SweepParam::Modes => {
                let (lo, hi) = ranges::MODES;
                Ok((lo..=hi).map(|m| m as f64).collect())
            }
            SweepParam::Pi3 => spec("pi3", ranges::PI3, 9, false),
            SweepParam::Pi4 => spec("pi4", ranges::PI4, 9, false),
            SweepParam::Pi7 => spec("pi7", ranges::PI7, 9, false),
            SweepParam::Pi9 => spec("pi9", ranges::PI9, 13, true),
        }
    }

    /// The scenario's own value of the parameter.
    pub fn current(self, scenario: &Scenario) -> f64 {
        let key = match self {
            SweepParam::Modes => "analysis.modes",
            SweepParam::Pi3 => "pi3",
            SweepParam::Pi4 => "pi4",
            SweepParam::Pi7 => "pi7",
            SweepParam::Pi9 => "pi9",
        };
        get_number(scenario, key).unwrap_or(f64::NAN)
    }
}

/// The mode shapes (current boundary and the other classic one) and the table.
pub fn modes(scenario: &Scenario) -> Result<ModesData> {
    let boundary = scenario.beam.boundary;
    let other = other_classic(boundary);
    let panel = mode_shapes(scenario, &[boundary, other], SHOWN_MODES);
    let curves: Vec<Points> = panel
        .series
        .iter()
        .map(|s| s.x.iter().copied().zip(s.y.iter().copied()).collect())
        .collect();
    let (first, second) = curves.split_at(curves.len().min(SHOWN_MODES));
    // A mode's sign is arbitrary: draw the other boundary's shape with the
    // sign that best matches the current one, so the two compare.
    let shapes = first
        .iter()
        .cloned()
        .zip(second.iter().cloned())
        .map(|(mine, mut other)| {
            let dot: f64 = mine.iter().zip(&other).map(|(a, b)| a.1 * b.1).sum();
            if dot < 0.0 {
                other.iter_mut().for_each(|p| p.1 = -p.1);
            }
            (mine, other)
        })
        .collect();
    let table = mode_table(scenario, &ModalBasis::of(scenario));
    Ok(ModesData {
        boundary,
        other,
        shapes,
        table,
    })
}

/// SS ↔ CC; any other boundary is compared with SS.
pub fn other_classic(boundary: Boundary) -> Boundary {
    match boundary {
        Boundary::SimplySupported => Boundary::ClampedClamped,
        _ => Boundary::SimplySupported,
    }
}

/// `values` with `current` inserted in order (if usable), and its index.
fn with_current(mut values: Vec<f64>, current: f64) -> (Vec<f64>, Option<usize>) {
    if !(current.is_finite() && current > 0.0) {
        return (values, None);
    }
    let at = values.partition_point(|&v| v < current);
    if values.get(at).is_some_and(|&v| v == current) {
        return (values, Some(at));
    }
    values.insert(at, current);
    (values, Some(at))
}

fn modal_sweep(panel: &crate::study::Panel, marker_at: Option<usize>) -> ModalSweep {
    let curves: Vec<Points> = panel
        .series
        .iter()
        .map(|s| s.x.iter().copied().zip(s.y.iter().copied()).collect())
        .collect();
    let markers = match marker_at {
        Some(i) => curves.iter().filter_map(|c| c.get(i).copied()).collect(),
        None => Vec::new(),
    };
    ModalSweep { curves, markers }
}

/// ω T0, ω̃ T0 against Π1 and ω̃ T0, ζ̃ against Π9 (log), current marked.
pub fn frequencies(scenario: &Scenario) -> Result<FrequenciesData> {
    let pi = PiGroups::of(scenario);
    let boundary = scenario.beam.boundary;
    let variants = [Variant {
        label: boundary.short(),
        scenario: scenario.clone(),
    }];
    let spec = SweepSpec::range;
    let (values, at) = with_current(spec("pi1", ranges::PI1, 41, false)?, pi.pi1);
    let [omega, mse_omega, _] = modal_panels(&variants, "pi1", "Π1", &values, false, SHOWN_MODES)?;
    let pi9_sweeps = if scenario.foundation.maxwell.is_empty() {
        Err("Π9 = τ1/T0 needs a Maxwell branch: this foundation is purely elastic".to_string())
    } else {
        let (values, at9) = with_current(spec("pi9", ranges::PI9, 61, true)?, pi.pi9);
        let [_, mse9, zeta9] = modal_panels(&variants, "pi9", "Π9", &values, true, SHOWN_MODES)?;
        Ok((modal_sweep(&mse9, at9), modal_sweep(&zeta9, at9)))
    };
    Ok(FrequenciesData {
        boundary,
        pi1: pi.pi1,
        omega_pi1: modal_sweep(&omega, at),
        mse_omega_pi1: modal_sweep(&mse_omega, at),
        pi9: pi.pi9,
        pi9_sweeps,
    })
}

/// Min-max decimation to at most about `max` points, keeping every peak.
pub fn decimate(time: &[f64], y: &[f64], max: usize) -> Points {
    let n = time.len().min(y.len());
    if n <= max {
        return (0..n).map(|i| (time[i], y[i])).collect();
    }
    let buckets = (max / 2).max(1);
    let mut out = Vec::with_capacity(2 * buckets);
    for b in 0..buckets {
        let lo = b * n / buckets;
        let hi = ((b + 1) * n / buckets).max(lo + 1).min(n);
        let (mut imin, mut imax) = (lo, lo);
        for i in lo..hi {
            if y[i] < y[imin] {
                imin = i;
            }
            if y[i] > y[imax] {
                imax = i;
            }
        }
        let (a, c) = if imin <= imax {
            (imin, imax)
        } else {
            (imax, imin)
        };
        out.push((time[a], y[a]));
        if c != a {
            out.push((time[c], y[c]));
        }
    }
    out
}

/// Memory the two runs' histories may take; longer runs keep every k-th
/// step point of their histories (peaks are still taken at every step).
const HISTORY_BUDGET_BYTES: f64 = 512e6;

/// Exact and MSE runs with histories, and the rail frames for scrubbing.
/// A run whose histories would not fit [`HISTORY_BUDGET_BYTES`] keeps every
/// k-th step point of them.
pub fn response(scenario: &Scenario, ctx: &JobContext) -> Result<ResponseData> {
    let steps = plan_grid(scenario, RunOptions::default().max_steps).map_or(0, |g| g.steps());
    // Per instant and method: m modal values and six scalar histories.
    let bytes = steps as f64 * (scenario.analysis.modes as f64 + 6.0) * 8.0 * 2.0;
    let stride = (bytes / HISTORY_BUDGET_BYTES).ceil().max(1.0) as usize;
    let progress = |f: f64| ctx.set_progress(0.95 * f);
    let options = RunOptions {
        keep_history: true,
        history_stride: stride,
        ..Default::default()
    };
    let run = run_scenario(
        scenario,
        Methods::Both,
        &options,
        Control {
            cancel: Some(ctx.cancel_flag()),
            progress: Some(&progress),
        },
    )?;
    let missing = || Error::invalid("run", "(no result)", "both methods run");
    let exact = run.report.exact.ok_or_else(missing)?;
    let mse = run.report.mse.ok_or_else(missing)?;
    let mut data = ResponseData {
        length: scenario.beam.length,
        duration: scenario.duration(),
        oscillator: exact.oscillator_acceleration_peak.is_some(),
        exact,
        mse,
        contact: (Vec::new(), Vec::new()),
        acceleration: (Vec::new(), Vec::new()),
        rail_x: Vec::new(),
        offsets: scenario.trailing.iter().map(|t| t.offset).collect(),
        frames: Vec::new(),
        note: None,
    };
    let histories = run
        .exact
        .as_ref()
        .and_then(|r| r.history.as_ref())
        .zip(run.mse.as_ref().and_then(|r| r.history.as_ref()));
    let Some((he, hm)) = histories else {
        return Err(missing());
    };
    if stride > 1 {
        data.note = Some(format!(
            "histories every {stride} steps (peaks at every step)"
        ));
    }

    let basis = ModalBasis::of(scenario);
    let length = scenario.beam.length;
    data.rail_x = (0..RAIL_POINTS)
        .map(|j| length * j as f64 / (RAIL_POINTS - 1) as f64)
        .collect();
    let n = he.len().min(hm.len());
    let count = n.min(MAX_FRAMES);
    for k in 0..count {
        if ctx.cancelled() {
            return Err(Error::Cancelled);
        }
        let i = if count <= 1 {
            0
        } else {
            k * (n - 1) / (count - 1)
        };
        let (qe, qm) = (he.modal_at(i), hm.modal_at(i));
        data.frames.push(RailFrame {
            time: he.time[i],
            position: he.position[i],
            exact: data
                .rail_x
                .iter()
                .map(|&x| basis.displacement(x, qe))
                .collect(),
            mse: data
                .rail_x
                .iter()
                .map(|&x| basis.displacement(x, qm))
                .collect(),
        });
    }
    data.contact = (
        decimate(&he.time, &he.contact_displacement, MAX_TRACE_POINTS),
        decimate(&hm.time, &hm.contact_displacement, MAX_TRACE_POINTS),
    );
    data.acceleration = (
        decimate(&he.time, &he.acceleration, MAX_TRACE_POINTS),
        decimate(&hm.time, &hm.acceleration, MAX_TRACE_POINTS),
    );
    ctx.set_progress(1.0);
    Ok(data)
}

/// The Peaks tab's data.
#[derive(Debug, Clone)]
pub struct PeaksData {
    /// The swept parameter.
    pub param: SweepParam,
    /// The scenario's own value of it.
    pub current: f64,
    /// One run per value, exact and MSE.
    pub points: Vec<PeakPoint>,
}

/// Peak responses against `param` over the paper's range, exact vs MSE.
pub fn peaks(scenario: &Scenario, param: SweepParam, ctx: &JobContext) -> Result<PeaksData> {
    let values = param.values()?;
    let pi = PiGroups::of(scenario);
    // Π7 moves K0; hold K1/K0 as the paper does (Π8 = ratio · Π7).
    let k1_ratio =
        (!scenario.foundation.maxwell.is_empty() && pi.pi7 > 0.0).then(|| pi.pi8 / pi.pi7);
    let apply = move |s: &mut Scenario, v: f64| -> Result<()> {
        match param {
            SweepParam::Modes => set_number(s, "analysis.modes", v),
            SweepParam::Pi3 => set_pi(s, 3, v),
            SweepParam::Pi4 => set_pi(s, 4, v),
            SweepParam::Pi7 => {
                set_pi(s, 7, v)?;
                match k1_ratio {
                    Some(r) => set_pi(s, 8, r * v),
                    None => Ok(()),
                }
            }
            SweepParam::Pi9 => set_pi(s, 9, v),
        }
    };
    let progress = |done: usize, total: usize| ctx.set_progress(done as f64 / total.max(1) as f64);
    let (points, _panels) = peak_panels(
        scenario,
        &apply,
        &values,
        param.label(),
        param.log(),
        &RunOptions::default(),
        DEFAULT_MAX_SWEEP_STEPS,
        SweepControl {
            cancel: Some(ctx.cancel_flag()),
            progress: Some(&progress),
        },
    )?;
    Ok(PeaksData {
        param,
        current: param.current(scenario),
        points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::preset::load_preset;
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
    use std::time::{Duration, Instant};

    /// Start `job` on a thread, cancel it once it reports progress, and
    /// return what it gave and how long it took to stop.
    fn cancel_when_running<T: Send + 'static>(
        job: impl FnOnce(&JobContext) -> Result<T> + Send + 'static,
    ) -> (Result<T>, Duration) {
        let cancel = Arc::new(AtomicBool::new(false));
        let progress = Arc::new(AtomicU64::new(0));
        let ctx = JobContext::new(Arc::clone(&cancel), Arc::clone(&progress));
        let handle = std::thread::spawn(move || job(&ctx));
        let watcher = JobContext::new(Arc::clone(&cancel), progress);
        let deadline = Instant::now() + Duration::from_secs(60);
        while watcher.progress() == 0.0 && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(2));
        }
        assert!(watcher.progress() > 0.0, "the job never started");
        let asked = Instant::now();
        cancel.store(true, Ordering::Relaxed);
        let result = handle.join().expect("no panic");
        (result, asked.elapsed())
    }

    /// 200 modes and 4 s after the exit: about 1.7 million steps.
    fn long_scenario() -> Scenario {
        let mut s = load_preset("uic60-soft").unwrap();
        s.analysis.modes = 200;
        s.analysis.tail = 4.0;
        s
    }

    /// The job ended as cancelled, within 5 s of the cancel.
    fn assert_cancelled_soon<T: std::fmt::Debug>((result, took): (Result<T>, Duration)) {
        assert!(
            matches!(result, Err(Error::Cancelled)),
            "{:?}",
            result.err()
        );
        assert!(took < Duration::from_secs(5), "stopped after {took:?}");
    }

    #[test]
    fn cancel_stops_a_running_response_with_nothing_kept() {
        let s = long_scenario();
        assert_cancelled_soon(cancel_when_running(move |ctx| response(&s, ctx)));
    }

    #[test]
    fn cancel_stops_a_running_peak_sweep() {
        let mut s = load_preset("uic60-soft").unwrap();
        s.analysis.tail = 20.0;
        assert_cancelled_soon(cancel_when_running(move |ctx| {
            peaks(&s, SweepParam::Modes, ctx)
        }));
    }

    #[test]
    fn decimation_keeps_the_extremes() {
        let t: Vec<f64> = (0..10_000).map(|i| i as f64).collect();
        let mut y = vec![0.0; 10_000];
        y[4321] = 5.0;
        y[777] = -3.0;
        let d = decimate(&t, &y, 100);
        assert!(d.len() <= 100);
        assert!(d.contains(&(4321.0, 5.0)) && d.contains(&(777.0, -3.0)));
    }

    #[test]
    fn the_current_value_is_inserted_in_order() {
        let (v, at) = with_current(vec![1.0, 2.0, 3.0], 2.5);
        assert_eq!(v, vec![1.0, 2.0, 2.5, 3.0]);
        assert_eq!(at, Some(2));
        let (v, at) = with_current(vec![1.0, 2.0], 2.0);
        assert_eq!((v.len(), at), (2, Some(1)));
    }
}
