//! The library's error type: every failure names what was wrong, where, and
//! what would have been accepted, so a front end can print it as it is.

use thiserror::Error;

/// Everything the library can refuse or fail at.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A value outside what the physics or the schema allows.
    #[error("{field} = {value}: {allowed}")]
    InvalidValue {
        /// Dotted path of the field, e.g. `beam.length` or `pi3`.
        field: String,
        /// The offending value as the user gave it (or as computed from it).
        value: String,
        /// What would have been accepted.
        allowed: String,
    },
    /// A scenario file or text that is not valid TOML for the schema.
    #[error("{source_name}: {message}")]
    Parse {
        /// File path or preset name.
        source_name: String,
        /// The parser's message, with line and column.
        message: String,
    },
    /// A preset name that is neither embedded nor a readable file.
    #[error("preset {name:?}: {reason}")]
    Preset {
        /// The name or path asked for.
        name: String,
        /// Why it could not be used, with the names that exist.
        reason: String,
    },
    /// Work refused before it starts because it would exceed a budget.
    #[error("{what}: {needed} exceeds the limit of {limit}{hint}")]
    Budget {
        /// What was counted, e.g. "time steps".
        what: String,
        /// How much the request would need.
        needed: String,
        /// The limit in force.
        limit: String,
        /// How to raise the limit, if it can be raised.
        hint: String,
    },
    /// The integration produced a non-finite or exploding state.
    #[error("numerical fault at step {step} (t = {time:.6} s): {what}")]
    Numerical {
        /// Index of the step that failed (1-based).
        step: usize,
        /// Time at the end of that step, s.
        time: f64,
        /// What went wrong.
        what: String,
    },
    /// A run was cancelled by its caller.
    #[error("cancelled")]
    Cancelled,
    /// Reading or writing a file failed.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
}

impl Error {
    /// Shorthand for [`Error::InvalidValue`].
    pub fn invalid(
        field: impl Into<String>,
        value: impl ToString,
        allowed: impl Into<String>,
    ) -> Self {
        Error::InvalidValue {
            field: field.into(),
            value: tidy_number(value.to_string()),
            allowed: allowed.into(),
        }
    }

    /// True when the error is the user's input (exit code 2 on the command line).
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            Error::InvalidValue { .. }
                | Error::Parse { .. }
                | Error::Preset { .. }
                | Error::Budget { .. }
        )
    }
}

/// A very large or small number (1e14 printed as 100000000000000) is shown
/// in exponent form, as the user would have typed it.
fn tidy_number(text: String) -> String {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v != 0.0 && !(1e-4..1e7).contains(&v.abs()) => format!("{v:e}"),
        _ => text,
    }
}

/// The library's result type.
pub type Result<T> = std::result::Result<T, Error>;
