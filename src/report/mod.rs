//! What both front ends print, written once: numbers to a fixed number of
//! significant digits, percentages, the exact-vs-MSE peaks table, the run
//! fields as columns, CSV (through the csv crate), and the provenance every
//! document carries (the build and the scenario's hash), and the check that
//! no number printed is NaN or infinite.

mod accuracy;
mod csv_text;
mod finite;
mod number;
mod peaks;
mod provenance;

pub use accuracy::{Accuracy, accuracy, share};
pub use csv_text::{cells_of, columns_of, csv, run_cells, run_columns};
pub use finite::{first_non_finite, require_finite};
pub use number::{DIGITS, number, optional, percent, relative_error, sig, tick};
pub use peaks::{PeakRow, peak_rows};
pub use provenance::{Provenance, Stamped, parse_comment, railvib_version};
