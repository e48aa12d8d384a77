//! A key as the help and the hint line describe it (tabs and the global
//! keys alike).

/// One key of a tab: what the help says, and the short form on the hint line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct KeyHelp {
    /// The keys ("←/→", "space").
    pub keys: &'static str,
    /// What they do, for the help.
    pub what: &'static str,
    /// The hint line's words ("scrub"), if shown there.
    pub hint: Option<&'static str>,
}

/// Shorthand for a [`KeyHelp`] with a hint.
pub const fn key(keys: &'static str, what: &'static str, hint: &'static str) -> KeyHelp {
    KeyHelp {
        keys,
        what,
        hint: Some(hint),
    }
}

/// Shorthand for a [`KeyHelp`] only in the help.
pub const fn help_only(keys: &'static str, what: &'static str) -> KeyHelp {
    KeyHelp {
        keys,
        what,
        hint: None,
    }
}
