//! The terminal UI (ratatui + crossterm): a front end over the library.

/// How the TUI is opened.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TuiOptions {
    /// Preset name or path to open.
    pub preset: String,
    /// Pure-ASCII markers and borders.
    pub ascii: bool,
    /// No colours (NO_COLOR set or asked for).
    pub no_color: bool,
}

/// Open the TUI on the real terminal until the user quits.
pub fn run_terminal(options: &TuiOptions) -> anyhow::Result<()> {
    let _ = options;
    anyhow::bail!("the terminal UI is not built yet")
}

/// Drive the TUI with scripted keys on a `width`×`height` TestBackend and
/// return the last frame as text (exactly `height` lines).
pub fn run_headless(
    options: &TuiOptions,
    width: u16,
    height: u16,
    keys: &str,
) -> anyhow::Result<String> {
    let _ = (options, width, height, keys);
    anyhow::bail!("the terminal UI is not built yet")
}
