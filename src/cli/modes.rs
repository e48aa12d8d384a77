//! `railvib modes`: the mode table.

use serde_json::json;

use super::args::{ModesArgs, TableFormat};
use super::scenario::resolve_count;
use super::table;
use crate::error::Result;
use crate::modal::{ModalBasis, ModeRow, mode_table};
use crate::report::{self, Provenance, Stamped};

/// The table as JSON, CSV or aligned text.
pub fn modes(args: &ModesArgs) -> Result<String> {
    let s = resolve_count(&args.scenario, args.modes)?;
    let rows = mode_table(&s, &ModalBasis::of(&s));
    report::require_finite(
        "modes",
        &rows,
        "the scenario's values are beyond what the modes compute in double precision",
    )?;
    Ok(match args.format {
        TableFormat::Json => {
            let doc = Stamped {
                provenance: &Provenance::of(&s),
                body: &json!({ "modes": rows }),
            };
            serde_json::to_string_pretty(&doc).expect("JSON") + "\n"
        }
        TableFormat::Csv => Provenance::of(&s).stamp_csv(&csv_rows(&rows)),
        TableFormat::Text => text_table(&s, &rows),
    })
}

fn text_table(s: &crate::model::Scenario, rows: &[ModeRow]) -> String {
    let n = report::number;
    let body: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            vec![
                r.index.to_string(),
                n(r.gamma),
                n(r.alpha),
                n(r.omega),
                n(r.omega_dimensionless),
                n(r.mse_omega),
                n(r.mse_omega_dimensionless),
                r.mse_damping_ratio.map_or("undefined".into(), n),
                n(r.mse_damping_rate),
            ]
        })
        .collect();
    let mut out = format!(
        "{} modes of {} ({}, L = {} m)\n{}",
        rows.len(),
        s.name,
        s.beam.boundary.name(),
        n(s.beam.length),
        table::render(
            &[
                "mode",
                "γ",
                "α (1/s²)",
                "ω (rad/s)",
                "ω·T0",
                "ω̃ (rad/s)",
                "ω̃·T0",
                "ζ̃",
                "2ζ̃ω̃ (1/s)",
            ],
            &body
        )
    );
    if rows.iter().any(|r| r.mse_damping_ratio.is_none()) {
        out.push_str(
            "ζ̃ undefined: ω̃ = 0, the mode is held by the foundation's dashpots alone (a pure dashpot of rate 2ζ̃ω̃)\n",
        );
    }
    out
}

fn csv_rows(rows: &[ModeRow]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).expect("numbers serialise");
    }
    String::from_utf8(w.into_inner().expect("in-memory writer")).expect("UTF-8")
}
