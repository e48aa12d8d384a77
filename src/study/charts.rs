//! The charts behind the paper's figures, for any base scenario: mode shapes,
//! modal frequencies and MSE damping against a parameter, and peak responses
//! (exact vs MSE) against a parameter. The paper's studies and the TUI's tabs
//! are both built from these.

use super::figure::{LineStyle, Panel, Series};
use super::sweep::{PeakPoint, PointRuns, SweepControl, run_points, scenarios_for};
use crate::dynamics::RunOptions;
use crate::error::Result;
use crate::modal::{ModalBasis, mode_table};
use crate::model::{Boundary, Key, Scenario};

const DIMENSIONLESS: &str = "(dimensionless)";

/// Points along the span for mode-shape curves.
pub const SHAPE_POINTS: usize = 241;

/// The first `count` mode shapes of each boundary, φ_i sqrt(ρ_bA_b L_b) against
/// x/L_b; the first boundary solid, the next dashed.
pub fn mode_shapes(base: &Scenario, boundaries: &[Boundary], count: usize) -> Panel {
    let l = base.beam.length;
    let mass = base.beam.mass_per_length() * l;
    let mut series = Vec::new();
    for (bi, &b) in boundaries.iter().enumerate() {
        let basis = ModalBasis::new(base, b, count);
        for m in &basis.modes {
            let x: Vec<f64> = (0..SHAPE_POINTS)
                .map(|j| j as f64 / (SHAPE_POINTS - 1) as f64)
                .collect();
            let y = x
                .iter()
                .map(|&xi| m.shape.eval(xi * l).phi * mass.sqrt())
                .collect();
            series.push(Series {
                label: format!("{} mode {} (γ = {:.4})", b.short(), m.index, m.gamma),
                x,
                y,
                style: style_of(bi),
                colour: m.index - 1,
            });
        }
    }
    Panel {
        title: format!("First {count} mode shapes"),
        x_label: "x / L_b (dimensionless)".into(),
        y_label: "φ_i · sqrt(ρ_b A_b L_b) (dimensionless)".into(),
        x_log: false,
        series,
    }
}

fn style_of(index: usize) -> LineStyle {
    if index == 0 {
        LineStyle::Solid
    } else {
        LineStyle::Dashed
    }
}

/// A base scenario and what distinguishes it in legends ("SS", "soft", …).
pub struct Variant<'a> {
    /// Legend prefix.
    pub label: &'a str,
    /// The scenario the sweep starts from.
    pub scenario: Scenario,
}

/// ω_i T0, ω̃_i T0 and ζ̃_i of the first `count` modes against `key`, one
/// set of curves per variant (first solid, then dashed).
pub fn modal_panels(
    variants: &[Variant<'_>],
    key: Key,
    key_label: &str,
    values: &[f64],
    x_log: bool,
    count: usize,
) -> Result<[Panel; 3]> {
    let mut omega = Vec::new();
    let mut mse_omega = Vec::new();
    let mut zeta = Vec::new();
    for (vi, v) in variants.iter().enumerate() {
        let mut base = v.scenario.clone();
        base.analysis.modes = count;
        let scenarios = scenarios_for(&base, values, &|s, x| key.set_number(s, x))?;
        let tables: Vec<_> = scenarios
            .iter()
            .map(|s| mode_table(s, &ModalBasis::of(s)))
            .collect();
        for i in 0..count {
            let curve = |f: &dyn Fn(&crate::modal::ModeRow) -> f64| Series {
                label: format!("{} mode {}", v.label, i + 1),
                x: values.to_vec(),
                y: tables.iter().map(|t| f(&t[i])).collect(),
                style: style_of(vi),
                colour: i,
            };
            omega.push(curve(&|r| r.omega_dimensionless));
            mse_omega.push(curve(&|r| r.mse_omega_dimensionless));
            zeta.push(curve(&|r| r.mse_damping_ratio.unwrap_or(f64::NAN)));
        }
    }
    let panel = |title: &str, y_label: &str, series| Panel {
        title: title.to_string(),
        x_label: format!("{key_label} {DIMENSIONLESS}"),
        y_label: y_label.to_string(),
        x_log,
        series,
    };
    Ok([
        panel("Modal frequencies ω_i T0", "ω_i T0 (dimensionless)", omega),
        panel(
            "MSE frequencies ω̃_i T0",
            "ω̃_i T0 (dimensionless)",
            mse_omega,
        ),
        panel("MSE damping ratios ζ̃_i", "ζ̃_i (dimensionless)", zeta),
    ])
}

/// Peak responses against `key`: the points' runs, and two panels — beam
/// displacement ÷ L0 and oscillator acceleration ÷ g, exact solid, MSE dashed.
#[allow(clippy::too_many_arguments)]
pub fn peak_panels(
    base: &Scenario,
    apply: &(dyn Fn(&mut Scenario, f64) -> Result<()> + Sync),
    values: &[f64],
    x_label: &str,
    x_log: bool,
    options: &RunOptions,
    max_total_steps: usize,
    control: SweepControl<'_>,
) -> Result<(Vec<PeakPoint>, [Panel; 2])> {
    let scenarios = scenarios_for(base, values, apply)?;
    let points = run_points(
        &scenarios,
        values,
        PointRuns::both(options, max_total_steps, control),
    )?;
    Ok((points.clone(), peak_panels_of(&points, x_label, x_log)))
}

/// The two peak panels of computed points.
pub fn peak_panels_of(points: &[PeakPoint], x_label: &str, x_log: bool) -> [Panel; 2] {
    let x: Vec<f64> = points.iter().map(|p| p.value).collect();
    let pick = |f: &dyn Fn(&PeakPoint) -> [Option<f64>; 2]| -> Vec<Series> {
        ["exact", "MSE"]
            .iter()
            .enumerate()
            .map(|(k, label)| Series {
                label: label.to_string(),
                x: x.clone(),
                y: points.iter().map(|p| f(p)[k].unwrap_or(f64::NAN)).collect(),
                style: style_of(k),
                colour: k,
            })
            .collect()
    };
    let beam = pick(&|p| {
        [
            p.runs.exact.map(|r| r.beam_displacement_peak_dimensionless),
            p.runs.mse.map(|r| r.beam_displacement_peak_dimensionless),
        ]
    });
    let accel = pick(&|p| {
        [
            p.runs
                .exact
                .and_then(|r| r.oscillator_acceleration_peak_dimensionless),
            p.runs
                .mse
                .and_then(|r| r.oscillator_acceleration_peak_dimensionless),
        ]
    });
    [
        Panel {
            title: "Peak beam displacement".into(),
            x_label: x_label.to_string(),
            y_label: "max |u| / L0 (dimensionless)".into(),
            x_log,
            series: beam,
        },
        Panel {
            title: "Peak oscillator acceleration".into(),
            x_label: x_label.to_string(),
            y_label: "max |v̈_a| / g (dimensionless)".into(),
            x_log,
            series: accel,
        },
    ]
}
