//! `railvib sweep`: one parameter over a range; peaks or modes per point.

use serde_json::json;

use super::args::{DataFormat, Quantity, SweepArgs};
use super::progress::ProgressBar;
use super::run::options;
use super::scenario::resolve;
use crate::dynamics::RunSummary;
use crate::error::Result;
use crate::study::{ModeSweep, PeakSweep, SweepControl, SweepSpec, sweep_modes, sweep_peaks};

/// Sweep and format.
pub fn sweep(args: &SweepArgs) -> Result<String> {
    let s = resolve(&args.scenario, args.solve.modes)?;
    let spec = SweepSpec {
        param: args.param.clone(),
        from: args.from,
        to: args.to,
        points: args.points,
        log: args.log,
    };
    match args.quantity {
        Quantity::Modes => {
            let result = sweep_modes(&s, &spec)?;
            Ok(match args.format {
                DataFormat::Json => serde_json::to_string_pretty(&result).expect("JSON") + "\n",
                DataFormat::Csv => modes_csv(&result),
            })
        }
        Quantity::Peaks => {
            let bar = ProgressBar::new(&format!("sweep {}", spec.param));
            let progress = |done: usize, total: usize| bar.update(done, total);
            let control = SweepControl {
                cancel: None,
                progress: Some(&progress),
            };
            let result = sweep_peaks(
                &s,
                &spec,
                args.solve.method.into(),
                &options(&args.solve, false),
                args.max_total_steps,
                control,
            )?;
            Ok(match args.format {
                DataFormat::Json => {
                    serde_json::to_string_pretty(&json!(result)).expect("JSON") + "\n"
                }
                DataFormat::Csv => peaks_csv(&result),
            })
        }
    }
}

const RUN_FIELDS: [&str; 8] = [
    "beam_displacement_peak",
    "contact_displacement_peak",
    "midspan_displacement_peak",
    "oscillator_acceleration_peak",
    "beam_displacement_peak_dimensionless",
    "oscillator_acceleration_peak_dimensionless",
    "steps",
    "dt",
];

fn run_cells(r: &Option<RunSummary>) -> Vec<String> {
    match r {
        None => vec![String::new(); RUN_FIELDS.len()],
        Some(r) => {
            let opt = |v: Option<f64>| v.map(|v| format!("{v:e}")).unwrap_or_default();
            vec![
                format!("{:e}", r.beam_displacement_peak),
                format!("{:e}", r.contact_displacement_peak),
                format!("{:e}", r.midspan_displacement_peak),
                opt(r.oscillator_acceleration_peak),
                format!("{:e}", r.beam_displacement_peak_dimensionless),
                opt(r.oscillator_acceleration_peak_dimensionless),
                r.steps.to_string(),
                format!("{:e}", r.dt),
            ]
        }
    }
}

fn peaks_csv(result: &PeakSweep) -> String {
    let mut header = vec![result.param.clone()];
    for m in ["exact", "mse"] {
        header.extend(RUN_FIELDS.iter().map(|f| format!("{m}_{f}")));
    }
    let mut out = header.join(",") + "\n";
    for p in &result.points {
        let mut row = vec![format!("{:e}", p.value)];
        row.extend(run_cells(&p.exact));
        row.extend(run_cells(&p.mse));
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

fn modes_csv(result: &ModeSweep) -> String {
    let mut out = format!(
        "{},index,gamma,alpha,omega,omega_dimensionless,mse_omega,mse_omega_dimensionless,mse_damping_ratio\n",
        result.param
    );
    for p in &result.points {
        for r in &p.modes {
            out.push_str(&format!(
                "{:e},{},{:e},{:e},{:e},{:e},{:e},{:e},{:e}\n",
                p.value,
                r.index,
                r.gamma,
                r.alpha,
                r.omega,
                r.omega_dimensionless,
                r.mse_omega,
                r.mse_omega_dimensionless,
                r.mse_damping_ratio
            ));
        }
    }
    out
}
