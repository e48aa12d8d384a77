//! What `merge` checks in each part before it copies anything: every row
//! complete (as many cells as the header has columns, the last line ended),
//! every cell a finite number (or empty, for a method that did not run),
//! every run field possible (peaks ≥ 0, a step > 0, at least one step), and
//! the part's checksum of its body. Refusals name the part and the line.

use serde::Serialize;
use serde_json::Value;

use crate::error::{Error, Result};
use crate::report;

/// What a run field may hold, from its name (`report::run_columns`).
fn run_field_allows(field: &str, v: f64) -> std::result::Result<(), &'static str> {
    if !v.is_finite() {
        return Err("a finite number");
    }
    if field.ends_with("_peak") || field.ends_with("_peak_dimensionless") {
        if v < 0.0 {
            return Err("a peak ≥ 0 (the largest of a magnitude)");
        }
    } else if field == "dt" {
        if v <= 0.0 {
            return Err("a time step > 0");
        }
    } else if field == "steps" && (v < 1.0 || v.fract() != 0.0) {
        return Err("a whole number of steps ≥ 1");
    }
    Ok(())
}

/// A refusal of `source` at `line` (1-based), when known.
fn at(source: &str, line: Option<usize>) -> String {
    match line {
        Some(n) => format!("{source} line {n}"),
        None => source.to_string(),
    }
}

fn edited(what: &str) -> String {
    format!("{what} (the part was cut short or edited after it was written)")
}

/// Check the rows of a CSV part: `body` is everything after its comment
/// line (the header, then the rows), which starts on line 2.
pub fn check_csv_rows(source: &str, body: &str) -> Result<()> {
    if !body.is_empty() && !body.ends_with('\n') {
        let line = body.lines().count() + 1;
        return Err(Error::invalid(
            at(source, Some(line)),
            "a last line without its end of line",
            edited("rows that end with a newline"),
        ));
    }
    let mut lines = body.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let runs = report::run_columns();
    // Each column's run field, for the exact and MSE columns.
    let fields: Vec<Option<&str>> = header
        .iter()
        .map(|h| {
            let f = h
                .strip_prefix("exact_")
                .or_else(|| h.strip_prefix("mse_"))?;
            runs.iter().find(|r| r.as_str() == f).map(|r| r.as_str())
        })
        .collect();
    for (i, line) in lines.enumerate() {
        let n = i + 3;
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != header.len() {
            return Err(Error::invalid(
                at(source, Some(n)),
                format!("a row of {} cells", cells.len()),
                edited(&format!("the header's {} columns", header.len())),
            ));
        }
        for ((cell, name), field) in cells.iter().zip(&header).zip(&fields) {
            if cell.is_empty() {
                continue;
            }
            let why = match cell.parse::<f64>() {
                Err(_) => Some("a finite number or an empty cell"),
                Ok(v) => match field {
                    Some(f) => run_field_allows(f, v).err(),
                    None => (!v.is_finite()).then_some("a finite number or an empty cell"),
                },
            };
            if let Some(why) = why {
                return Err(Error::invalid(
                    at(source, Some(n)),
                    format!("{name} {}", crate::files::clip(cell)),
                    edited(why),
                ));
            }
        }
    }
    Ok(())
}

/// The line of `key` in point `point` (0-based) of a JSON part as `sweep`
/// writes it (pretty-printed: a point's fields six spaces in), if found.
fn json_line(text: &str, point: usize, key: &str) -> Option<usize> {
    let mut seen = 0;
    let mut inside = false;
    let needle = format!("\"{key}\":");
    for (i, line) in text.lines().enumerate() {
        if line.starts_with("      \"value\":") {
            if inside {
                return None;
            }
            if seen == point {
                inside = true;
            }
            seen += 1;
        }
        if inside && line.trim_start().starts_with(&needle) {
            return Some(i + 1);
        }
    }
    None
}

/// Check the run fields of every point of a JSON part (`text` its text, to
/// find the line of a refused value).
pub fn check_json_points<P: Serialize>(source: &str, text: &str, points: &[P]) -> Result<()> {
    let runs = report::run_columns();
    for (i, p) in points.iter().enumerate() {
        let value = serde_json::to_value(p).expect("JSON");
        for method in ["exact", "mse"] {
            let Some(Value::Object(fields)) = value.get(method) else {
                continue;
            };
            for f in &runs {
                let v = match fields.get(f.as_str()) {
                    Some(Value::Number(n)) => n.as_f64().unwrap_or(f64::NAN),
                    _ => continue,
                };
                if let Err(why) = run_field_allows(f, v) {
                    return Err(Error::invalid(
                        at(source, json_line(text, i, f)),
                        format!("point {} {method}.{f} {v}", i + 1),
                        edited(why),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Refuse a part whose body does not give the checksum it carries; a part
/// without one (from an older build) is merged with a warning on stderr.
pub fn check_checksum(
    source: &str,
    key: &str,
    carried: Option<&str>,
    computed: &str,
) -> Result<()> {
    match carried {
        Some(c) if c == computed => Ok(()),
        Some(c) => Err(Error::invalid(
            source,
            format!("{key} {}", crate::files::clip(c)),
            format!(
                "the SHA-256 of the part's {}, {computed} (the part was cut short or edited after it was written)",
                if key.starts_with("points") {
                    "points"
                } else {
                    "header and rows"
                }
            ),
        )),
        None => {
            use std::io::Write;
            let _ = writeln!(
                std::io::stderr().lock(),
                "railvib: warning: {source} carries no {key} (a part of an older build): its rows are checked for shape and numbers only"
            );
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_cells_and_run_fields_are_checked_by_line() {
        let body = "pi9,exact_beam_displacement_peak,exact_steps,exact_dt,mse_error_beam_displacement_peak\n\
                    1e-3,0.1,10,0.01,-0.2\n";
        check_csv_rows("p", body).unwrap();
        let msg = |b: &str| check_csv_rows("p", b).unwrap_err().to_string();
        let cut = msg(&body.replace("0.01,-0.2\n", "0.0"));
        assert!(cut.starts_with("p line 3"), "{cut}");
        let short = msg(&body.replace(",-0.2", ""));
        assert!(short.starts_with("p line 3 = a row of 4 cells"), "{short}");
        for (bad, why) in [
            ("0.1,", "hello,"),
            ("0.1,", "NaN,"),
            ("0.1,", "-1,"),
            ("10,", "0,"),
            ("0.01,", "0,"),
        ] {
            let m = msg(&body.replacen(bad, why, 1));
            assert!(m.starts_with("p line 3 = "), "{m}");
            assert!(m.contains(why.trim_end_matches(',')), "{m}");
        }
        // An empty cell is a method that did not run.
        check_csv_rows("p", &body.replace("0.1,", ",")).unwrap();
    }

    #[test]
    fn a_checksum_that_does_not_match_is_refused() {
        check_checksum("p", "body_sha256", Some("ab"), "ab").unwrap();
        let m = check_checksum("p", "body_sha256", Some("ab"), "cd")
            .unwrap_err()
            .to_string();
        assert!(
            m.starts_with("p = body_sha256 ab") && m.contains("cd"),
            "{m}"
        );
        check_checksum("p", "body_sha256", None, "cd").unwrap();
    }
}
