//! `railvib modes`: the mode table.

use serde_json::json;

use super::args::{ModesArgs, TableFormat};
use super::scenario::resolve;
use super::table;
use crate::error::Result;
use crate::modal::{ModalBasis, ModeRow, mode_table};

/// The table as JSON, CSV or aligned text.
pub fn modes(args: &ModesArgs) -> Result<String> {
    let s = resolve(&args.scenario, args.modes)?;
    let rows = mode_table(&s, &ModalBasis::of(&s));
    Ok(match args.format {
        TableFormat::Json => {
            serde_json::to_string_pretty(&json!({ "modes": rows })).expect("JSON") + "\n"
        }
        TableFormat::Csv => csv_rows(&rows),
        TableFormat::Text => {
            let body: Vec<Vec<String>> = rows
                .iter()
                .map(|r| {
                    vec![
                        r.index.to_string(),
                        format!("{:.4}", r.gamma),
                        format!("{:.4e}", r.alpha),
                        format!("{:.2}", r.omega),
                        format!("{:.3}", r.omega_dimensionless),
                        format!("{:.2}", r.mse_omega),
                        format!("{:.3}", r.mse_omega_dimensionless),
                        format!("{:.5}", r.mse_damping_ratio),
                    ]
                })
                .collect();
            format!(
                "{} modes of {} ({}, L = {:.3} m)\n{}",
                rows.len(),
                s.name,
                s.beam.boundary.name(),
                s.beam.length,
                table::render(
                    &[
                        "mode",
                        "γ",
                        "α (1/s²)",
                        "ω (rad/s)",
                        "ω·T0",
                        "ω̃ (rad/s)",
                        "ω̃·T0",
                        "ζ̃"
                    ],
                    &body
                )
            )
        }
    })
}

fn csv_rows(rows: &[ModeRow]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).expect("numbers serialise");
    }
    String::from_utf8(w.into_inner().expect("in-memory writer")).expect("UTF-8")
}
