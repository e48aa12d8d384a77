//! `railvib run`: peaks for the exact method and MSE, as JSON, CSV or text,
//! and time histories as CSV with `--history`.

use std::fs;
use std::path::Path;

use super::args::{RunArgs, SolveArgs, TableFormat};
use super::scenario::resolve;
use super::table;
use crate::dynamics::{
    Control, History, RunOptions, RunReport, RunSummary, ScenarioRun, run_scenario,
};
use crate::error::{Error, Result};
use crate::model::Scenario;

/// Run options from the command line.
pub fn options(solve: &SolveArgs, keep_history: bool) -> RunOptions {
    RunOptions {
        scheme: solve.scheme.into(),
        keep_history,
        history_stride: 1,
        max_steps: solve.max_steps,
    }
}

/// Run and format.
pub fn run(args: &RunArgs) -> Result<String> {
    let s = resolve(&args.scenario, args.solve.modes)?;
    if let Some(path) = &args.history {
        check_writable(path)?;
    }
    let result = run_scenario(
        &s,
        args.solve.method.into(),
        &options(&args.solve, args.history.is_some()),
        Control::default(),
    )?;
    if let Some(path) = &args.history {
        write_history(path, &result)?;
    }
    Ok(match args.format {
        TableFormat::Json => serde_json::to_string_pretty(&result.report).expect("JSON") + "\n",
        TableFormat::Csv => csv_report(&result.report),
        TableFormat::Text => text_report(&s, &result.report),
    })
}

fn history_error(path: &Path, e: std::io::Error) -> Error {
    Error::invalid(
        "--history",
        path.display(),
        format!("a file path that can be written ({e})"),
    )
}

fn check_writable(path: &Path) -> Result<()> {
    let exists = path.exists();
    fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| history_error(path, e))?;
    if !exists {
        let _ = fs::remove_file(path);
    }
    Ok(())
}

/// The history CSV: t, x_v, then per method contact and midspan displacement,
/// oscillator absolute acceleration and contact force.
fn write_history(path: &Path, run: &ScenarioRun) -> Result<()> {
    let runs: Vec<(&str, &History)> = [("exact", &run.exact), ("mse", &run.mse)]
        .into_iter()
        .filter_map(|(name, r)| {
            r.as_ref()
                .and_then(|r| r.history.as_ref())
                .map(|h| (name, h))
        })
        .collect();
    let Some((_, first)) = runs.first() else {
        return Ok(());
    };
    let mut header = vec!["t_s".to_string(), "x_v_m".to_string()];
    for (name, _) in &runs {
        for col in [
            "contact_displacement_m",
            "midspan_displacement_m",
            "oscillator_acceleration_m_s2",
            "contact_force_n",
        ] {
            header.push(format!("{name}_{col}"));
        }
    }
    let mut text = header.join(",") + "\n";
    for i in 0..first.len() {
        let mut row = vec![
            format!("{:.9e}", first.time[i]),
            format!("{:.9e}", first.position[i]),
        ];
        for (_, h) in &runs {
            row.push(format!("{:.9e}", h.contact_displacement[i]));
            row.push(format!("{:.9e}", h.midspan_displacement[i]));
            row.push(format!("{:.9e}", h.acceleration[i]));
            row.push(format!("{:.9e}", h.contact_force[i]));
        }
        text.push_str(&row.join(","));
        text.push('\n');
    }
    let tmp = path.with_extension("csv.tmp");
    fs::write(&tmp, text)
        .and_then(|_| fs::rename(&tmp, path))
        .map_err(|e| history_error(path, e))
}

fn csv_report(report: &RunReport) -> String {
    let mut out = String::from(
        "method,beam_displacement_peak,contact_displacement_peak,midspan_displacement_peak,oscillator_acceleration_peak,beam_displacement_peak_dimensionless,oscillator_acceleration_peak_dimensionless,steps,dt,elapsed_ms,scheme\n",
    );
    for (name, r) in [("exact", report.exact), ("mse", report.mse)] {
        if let Some(r) = r {
            let opt = |v: Option<f64>| v.map(|v| format!("{v:e}")).unwrap_or_default();
            out.push_str(&format!(
                "{name},{:e},{:e},{:e},{},{:e},{},{},{:e},{:.3},{}\n",
                r.beam_displacement_peak,
                r.contact_displacement_peak,
                r.midspan_displacement_peak,
                opt(r.oscillator_acceleration_peak),
                r.beam_displacement_peak_dimensionless,
                opt(r.oscillator_acceleration_peak_dimensionless),
                r.steps,
                r.dt,
                r.elapsed_ms,
                r.scheme.name()
            ));
        }
    }
    out
}

/// A signed percentage to one decimal, without "-0.0".
fn percent(p: f64) -> String {
    if p.abs() < 0.05 {
        "0.0 %".into()
    } else {
        format!("{p:+.1} %")
    }
}

fn text_report(s: &Scenario, report: &RunReport) -> String {
    let any = report
        .exact
        .or(report.mse)
        .expect("at least one method ran");
    let mut out = format!(
        "{}: {} beam, L = {:.3} m, {} modes; {} steps of {:.4} ms ({} scheme)\n",
        s.name,
        s.beam.boundary.name(),
        s.beam.length,
        s.analysis.modes,
        any.steps,
        any.dt * 1e3,
        any.scheme.name()
    );
    type Field = fn(&RunSummary) -> Option<f64>;
    let fields: [(&str, &str, f64, Field); 5] = [
        ("beam displacement peak", "mm", 1e3, |r| {
            Some(r.beam_displacement_peak)
        }),
        ("contact displacement peak", "mm", 1e3, |r| {
            Some(r.contact_displacement_peak)
        }),
        ("midspan displacement peak", "mm", 1e3, |r| {
            Some(r.midspan_displacement_peak)
        }),
        ("oscillator acceleration peak", "m/s²", 1.0, |r| {
            r.oscillator_acceleration_peak
        }),
        ("  as a fraction of g", "g", 1.0, |r| {
            r.oscillator_acceleration_peak_dimensionless
        }),
    ];
    let cell = |r: Option<RunSummary>, f: fn(&RunSummary) -> Option<f64>, k: f64, unit: &str| {
        r.and_then(|r| f(&r))
            .map_or("—".to_string(), |v| format!("{:.5} {unit}", v * k))
    };
    let rows: Vec<Vec<String>> = fields
        .iter()
        .map(|&(name, unit, k, f)| {
            let err = match (
                report.exact.and_then(|r| f(&r)),
                report.mse.and_then(|r| f(&r)),
            ) {
                (Some(e), Some(m)) if e != 0.0 => percent((m - e) / e * 100.0),
                _ => "—".into(),
            };
            vec![
                name.to_string(),
                cell(report.exact, f, k, unit),
                cell(report.mse, f, k, unit),
                err,
            ]
        })
        .collect();
    out.push_str(&table::render(&["", "exact", "MSE", "MSE error"], &rows));
    let time =
        |r: Option<RunSummary>| r.map_or("—".to_string(), |r| format!("{:.2} ms", r.elapsed_ms));
    out.push_str(&format!(
        "solver time: exact {}, MSE {}\n",
        time(report.exact),
        time(report.mse)
    ));
    out
}
