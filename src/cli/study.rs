//! `railvib study figN`: a figure of the paper as JSON or CSV, and as SVG.

use std::path::Path;

use super::args::{DataFormat, StudyArgs};
use super::output;
use super::progress::ProgressBar;
use crate::dynamics::RunOptions;
use crate::error::{Error, Result};
use crate::report::{Provenance, Stamped};
use crate::study::paper::paper_case;
use crate::study::{
    DEFAULT_MAX_SWEEP_STEPS, Figure, Study, SweepControl, mse_speed, study, study_svg,
};

fn compute(figure: Figure, args: &StudyArgs) -> Result<Study> {
    let bar = ProgressBar::new(&format!("study {}", figure.name()), args.quiet);
    let progress = |done: usize, total: usize| bar.update(done, total);
    let options = RunOptions {
        scheme: args.scheme.into(),
        ..RunOptions::default()
    };
    study(
        figure,
        &options,
        DEFAULT_MAX_SWEEP_STEPS,
        SweepControl {
            cancel: None,
            progress: Some(&progress),
        },
    )
}

fn write_svg(flag: &str, path: &Path, figure: &Study) -> Result<()> {
    let text = study_svg(figure)?;
    output::write(flag, path, &text)
}

/// Compute and format.
pub fn run_study(args: &StudyArgs) -> Result<String> {
    if args.figure == "all" {
        let dir = args.svg_dir.as_ref().ok_or_else(|| {
            Error::invalid(
                "study",
                "all",
                "`all` together with --svg-dir DIR (it writes DIR/fig4.svg … DIR/fig10.svg)",
            )
        })?;
        std::fs::create_dir_all(dir).map_err(|e| {
            Error::invalid(
                "--svg-dir",
                dir.display(),
                format!("a directory that can be created ({e})"),
            )
        })?;
        for f in Figure::ALL {
            output::check("--svg-dir", &dir.join(format!("{}.svg", f.name())))?;
        }
        let mut out = String::new();
        for f in Figure::ALL {
            let s = compute(f, args)?;
            let path = dir.join(format!("{}.svg", f.name()));
            write_svg("--svg-dir", &path, &s)?;
            out.push_str(&format!("{}\n", path.display()));
        }
        return Ok(out);
    }
    if args.figure == mse_speed::NAME {
        if let Some(path) = &args.svg {
            output::check("--svg", path)?;
        }
        let bar = ProgressBar::new(&format!("study {}", mse_speed::NAME), args.quiet);
        let progress = |done: usize, total: usize| bar.update(done, total);
        let options = RunOptions {
            scheme: args.scheme.into(),
            ..RunOptions::default()
        };
        let s = mse_speed::mse_against_speed(&options, DEFAULT_MAX_SWEEP_STEPS, Some(&progress))?;
        return finish(&s, args);
    }
    let figure = Figure::parse(&args.figure).map_err(|e| match e {
        Error::InvalidValue {
            field,
            value,
            allowed,
        } => Error::InvalidValue {
            field,
            value,
            allowed: format!("{allowed}, or {} (every shipped preset)", mse_speed::NAME),
        },
        other => other,
    })?;
    if let Some(dir) = &args.svg_dir {
        return Err(Error::invalid(
            "--svg-dir",
            dir.display(),
            "only with `study all` (for one figure use --svg FILE)",
        ));
    }
    if let Some(path) = &args.svg {
        output::check("--svg", path)?;
    }
    let s = compute(figure, args)?;
    finish(&s, args)
}

/// Write the SVG if asked, and format the study for stdout.
fn finish(s: &Study, args: &StudyArgs) -> Result<String> {
    crate::report::require_finite(
        "study",
        s,
        "a point of the study is beyond what the model computes in double precision",
    )?;
    if let Some(path) = &args.svg {
        write_svg("--svg", path, s)?;
    }
    // A study varies its parameters around the paper's case: its hash is that case's.
    let provenance = Provenance::of(&paper_case());
    Ok(match args.format {
        DataFormat::Json => {
            let doc = Stamped {
                provenance: &provenance,
                body: s,
            };
            serde_json::to_string_pretty(&doc).expect("JSON") + "\n"
        }
        DataFormat::Csv => provenance.stamp_csv(&s.to_csv()),
    })
}
