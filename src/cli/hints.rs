//! The command line's words for what the library reports as data: the flag
//! that set a value the library names by its own field, and how to raise a
//! budget. The library never names a flag; this is the only place that does.

use crate::error::{Error, Limit};
use crate::model::set::ASSIGNMENT;
use crate::study::shard::SHARD;
use crate::study::sweep::part;

/// The flag behind a field the library names.
fn flag_of(field: &str) -> Option<String> {
    let flag = match field {
        ASSIGNMENT => "--set",
        part::PARAM => "--param",
        part::FROM => "--from",
        part::TO => "--to",
        part::POINTS => "--points",
        part::PARAM2 => "--param2",
        part::FROM2 => "--from2",
        part::TO2 => "--to2",
        part::POINTS2 => "--points2",
        SHARD => "--shard",
        _ => return None,
    };
    Some(flag.to_string())
}

/// How to raise or avoid a budget, in flags.
fn budget_hint(limit: Limit) -> &'static str {
    match limit {
        Limit::Steps => "raise it with --max-steps, or shorten the window, or use fewer modes",
        Limit::ReferenceWork => "use --scheme fast, fewer modes, or raise --max-steps",
        Limit::Work => {
            "raise it with --max-steps, or use fewer vehicles (contacts) or modes, or shorten the window"
        }
        Limit::ReferenceModes => "use --scheme fast",
        Limit::SweepSteps => "use fewer points or modes, or raise --max-total-steps",
        Limit::ModeSweepCells => "use fewer --points or --modes",
    }
}

/// The error as the command line shows it: flags for the library's fields,
/// and a hint after a budget.
pub fn describe(e: &Error) -> String {
    match e {
        Error::Budget { limit, .. } => format!("{e}; {}", budget_hint(*limit)),
        other => other.clone().renamed(flag_of).to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn library_fields_become_flags_and_budgets_get_their_flag() {
        let e = Error::invalid(part::POINTS, 0, "a whole number from 1 to 10000");
        assert!(describe(&e).starts_with("--points = 0"));
        let b = Error::Budget {
            limit: Limit::SweepSteps,
            what: "sweep time steps".into(),
            needed: "9".into(),
            cap: "1".into(),
        };
        assert!(describe(&b).contains("--max-total-steps"));
    }
}
