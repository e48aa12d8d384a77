//! The TUI's words for what the library reports as data: which field or key
//! changes a refused value, and how to get under a budget — in fields of the
//! Parameters tab (or `e` from any tab) and keys of the tab, never in
//! command-line flags. `cli/hints.rs` is the command line's counterpart.

use crate::error::{Error, Limit};
use crate::model::fields;

use super::worker::Failure;

/// A field as the TUI names it: its label and key ("max time step (analysis.max_step)").
fn field(f: &fields::Field) -> String {
    format!("{} ({})", f.label, f.path)
}

/// How to get under a budget with what the TUI offers.
fn budget_hint(limit: Limit) -> String {
    match limit {
        Limit::Steps => format!(
            "to take fewer steps, raise {} or set it to none, shorten {}, or use fewer {} \
             (Parameters tab, or e from any tab; u undoes the last edit)",
            field(&fields::MAX_STEP),
            field(&fields::TAIL),
            field(&fields::MODES)
        ),
        Limit::SweepSteps => format!(
            "narrow the sweep (f and t set its range, a goes back to the automatic one), \
             or use fewer {} or a larger {}",
            field(&fields::MODES),
            field(&fields::MAX_STEP)
        ),
        Limit::ModeSweepCells => format!("use fewer {}", field(&fields::MODES)),
        Limit::Work => format!(
            "use fewer vehicles or {}, or shorten {} (Parameters tab, or e from any tab)",
            field(&fields::MODES),
            field(&fields::TAIL)
        ),
        // The TUI always runs the fast scheme; these cannot arise here.
        Limit::ReferenceWork | Limit::ReferenceModes => format!(
            "use fewer {} (the TUI runs the fast scheme)",
            field(&fields::MODES)
        ),
    }
}

/// A library error in the TUI's words.
pub fn describe(e: &Error) -> String {
    match e {
        Error::Budget { limit, .. } => format!("{e}; {}", budget_hint(*limit)),
        Error::Numerical { .. } => format!(
            "{e}; try a smaller {} or fewer {}",
            field(&fields::MAX_STEP),
            field(&fields::MODES)
        ),
        other => other.to_string(),
    }
}

/// A failed job in the TUI's words.
pub fn failure(f: &Failure) -> String {
    match f {
        Failure::Refused(e) => describe(e),
        Failure::Panicked(message) => {
            format!("internal error: the computation panicked ({message}); the app is still usable")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every budget's hint, as the TUI shows it.
    fn every_budget() -> Vec<String> {
        [
            Limit::Steps,
            Limit::ReferenceWork,
            Limit::Work,
            Limit::ReferenceModes,
            Limit::SweepSteps,
            Limit::ModeSweepCells,
        ]
        .into_iter()
        .map(|limit| {
            describe(&Error::Budget {
                limit,
                what: "time steps".into(),
                needed: "1.272e9".into(),
                cap: "2000000".into(),
            })
        })
        .collect()
    }

    #[test]
    fn budget_hints_name_fields_and_never_a_flag() {
        for text in every_budget() {
            assert!(!text.contains("--"), "a flag in {text:?}");
            assert!(text.contains("1.272e9"), "the whole number in {text:?}");
        }
        assert!(every_budget()[0].contains(fields::MAX_STEP.path));
    }
}
