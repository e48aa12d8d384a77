//! How the TUI is opened, and what a scripted run ended with.

/// How the TUI is opened.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TuiOptions {
    /// Preset name or path to open.
    pub preset: String,
    /// Pure-ASCII markers and borders.
    pub ascii: bool,
    /// No colours (NO_COLOR set or asked for).
    pub no_color: bool,
    /// Start the demo tour.
    pub demo: bool,
}

/// What a scripted run ended with.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HeadlessRun {
    /// The last frame as text.
    pub frame: String,
    /// The steps of the script taken when the app quit (None: it did not).
    pub quit_after: Option<usize>,
}
