//! The terminal UI (ratatui + crossterm): a front end over the library.
//!
//! Five tabs — Parameters, Modes, Frequencies, Response, Peaks — over one
//! scenario. The state ([`app`]) changes only by actions ([`action`],
//! [`update`]); drawing ([`ui`]) is a pure function of it; everything that
//! computes runs on worker threads ([`worker`], [`jobs`]) and comes back
//! tagged with the parameter generation it was computed for, so older
//! results show as stale. The loop ([`event_loop`]) is generic over the
//! backend: [`run_terminal`] drives it from crossterm, [`run_headless`] from
//! a key script on ratatui's `TestBackend`.

mod action;
mod app;
mod editor;
mod event_loop;
mod form;
mod format;
mod headless;
mod jobs;
mod presets;
mod script;
mod terminal;
mod theme;
mod ui;
mod update;
mod worker;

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
///
/// The terminal is restored on every way out, panics included. Errors
/// before the terminal is taken (an unknown preset, no terminal) are
/// returned as they are.
pub fn run_terminal(options: &TuiOptions) -> anyhow::Result<()> {
    terminal::run(options)
}

/// Drive the TUI with scripted keys on a `width`×`height` TestBackend and
/// return the last frame as text (exactly `height` lines).
///
/// `keys` is space-separated tokens: a single character types it;
/// `<tab> <backtab> <enter> <esc> <up> <down> <left> <right> <space>
/// <ctrl-c>` (also `<backspace> <delete> <home> <end> <pageup> <pagedown>`)
/// press keys; `<wait>` waits until the background work is done and its
/// results are shown. A bad token is an error naming it and the allowed ones.
pub fn run_headless(
    options: &TuiOptions,
    width: u16,
    height: u16,
    keys: &str,
) -> anyhow::Result<String> {
    headless::run(options, width, height, keys)
}
