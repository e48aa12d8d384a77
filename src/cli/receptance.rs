//! `railvib receptance`: u(X)/F(X0) against frequency, from the complex
//! modulus and from the MSE modes (docs/THEORY.md §7.1).

use serde_json::json;

use super::args::{DataFormat, ReceptanceArgs};
use super::output;
use super::scenario::resolve_count;
use crate::error::{Error, Result};
use crate::modal::{ModalBasis, ReceptancePoint, receptance as compute};
use crate::model::FoundationLaw;
use crate::model::limits::{MAX_FREQUENCY_HZ, MAX_RECEPTANCE_POINTS};
use crate::report::{self, Provenance};
use crate::study::{receptance_study, study_svg};

fn frequencies(args: &ReceptanceArgs) -> Result<Vec<f64>> {
    let (a, b, n) = (args.from, args.to, args.points);
    if !(a.is_finite() && a >= 0.0) {
        return Err(Error::invalid("--from", a, "a frequency ≥ 0 Hz"));
    }
    if args.log && a <= 0.0 {
        return Err(Error::invalid("--from", a, "a frequency > 0 Hz with --log"));
    }
    if !(b.is_finite() && b >= a && b <= MAX_FREQUENCY_HZ) {
        return Err(Error::invalid(
            "--to",
            b,
            format!("a frequency ≥ --from ({a} Hz), at most {MAX_FREQUENCY_HZ:e} Hz"),
        ));
    }
    if !(1..=MAX_RECEPTANCE_POINTS).contains(&n) || (n == 1 && b > a) {
        return Err(Error::invalid(
            "--points",
            n,
            format!("a whole number from 2 to {MAX_RECEPTANCE_POINTS} (1 when --from equals --to)"),
        ));
    }
    Ok((0..n)
        .map(|j| {
            let t = if n > 1 {
                j as f64 / (n - 1) as f64
            } else {
                0.0
            };
            if args.log {
                a * (b / a).powf(t)
            } else {
                a + (b - a) * t
            }
        })
        .collect())
}

/// Compute and format.
pub fn receptance(args: &ReceptanceArgs) -> Result<String> {
    let s = resolve_count(&args.scenario, args.modes)?;
    let l = s.beam.length;
    let place = |flag: &str, v: Option<f64>, default: f64| match v {
        None => Ok(default),
        Some(x) if x.is_finite() && (0.0..=l).contains(&x) => Ok(x),
        Some(x) => Err(Error::invalid(
            flag,
            x,
            format!("a position from 0 to {l} m (the span)"),
        )),
    };
    let at = place("--at", args.at, 0.5 * l)?;
    let load_at = place("--load-at", args.load_at, at)?;
    let freqs = frequencies(args)?;
    if let Some(path) = &args.svg {
        output::check("--svg", path)?;
    }
    let basis = ModalBasis::of(&s);
    let points = compute(&s, &basis, at, load_at, &freqs);
    for p in &points {
        report::require_finite(
            &format!("receptance at {:e} Hz", p.frequency_hz),
            p,
            "the scenario's values are beyond what the modal sum computes in double precision",
        )?;
    }
    if let Some(path) = &args.svg {
        let caption = format!(
            "{}: u({} m)/F({} m), {} modes, {} foundation",
            s.name,
            report::number(at),
            report::number(load_at),
            basis.modes.len(),
            s.foundation.name()
        );
        let text = study_svg(&receptance_study(&points, &caption, args.log))?;
        output::write("--svg", path, &text)?;
    }
    Ok(match args.format {
        DataFormat::Json => {
            let provenance = Provenance::of(&s);
            let doc = json!({
                "railvib_version": provenance.railvib_version,
                "scenario_hash": provenance.scenario_hash,
                "scenario": s.name,
                "foundation_law": s.foundation.name(),
                "modes": basis.modes.len(),
                "at_m": at,
                "load_at_m": load_at,
                "points": points,
            });
            serde_json::to_string_pretty(&doc).expect("JSON") + "\n"
        }
        DataFormat::Csv => Provenance::of(&s).stamp_csv(&csv(&points)),
    })
}

fn csv(points: &[ReceptancePoint]) -> String {
    let mut out = String::from(
        "frequency_hz,exact_magnitude_m_per_n,exact_phase_deg,mse_magnitude_m_per_n,mse_phase_deg\n",
    );
    for p in points {
        out.push_str(&format!(
            "{:?},{:?},{:?},{:?},{:?}\n",
            p.frequency_hz,
            p.exact.magnitude_m_per_n,
            p.exact.phase_deg,
            p.mse.magnitude_m_per_n,
            p.mse.phase_deg
        ));
    }
    out
}
