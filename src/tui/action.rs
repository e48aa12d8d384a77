//! What a key press means, given what has the keyboard: a text input takes
//! characters; otherwise keys are commands. Only presses reach here.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use super::app::{App, Popup, Tab};

/// Something the user asked for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Leave the app.
    Quit,
    /// Show or hide the help.
    ToggleHelp,
    /// Close a popup, cancel an edit, or cancel a run.
    Back,
    /// Show a tab.
    GoTab(Tab),
    /// Next tab.
    NextTab,
    /// Previous tab.
    PrevTab,
    /// Up a row.
    Up,
    /// Down a row.
    Down,
    /// Left (previous column, frame or parameter).
    Left,
    /// Right (next column, frame or parameter).
    Right,
    /// Up a page.
    PageUp,
    /// Down a page.
    PageDown,
    /// To the start.
    Home,
    /// To the end.
    End,
    /// Edit, confirm, load, or run again.
    Enter,
    /// Step the value up.
    Increase,
    /// Step the value down.
    Decrease,
    /// Play or pause the rail animation.
    TogglePlay,
    /// Cancel the run of this tab.
    Cancel,
    /// Open the preset picker.
    Presets,
    /// Save as a user preset.
    Save,
    /// Reset to the preset.
    Reset,
    /// Answer yes.
    Yes,
    /// Answer no.
    No,
    /// Type a character.
    Type(char),
    /// Delete before the cursor.
    Backspace,
    /// Delete under the cursor.
    Delete,
}

/// The action of a key press, if it has one.
pub fn action_for(app: &App, key: KeyEvent) -> Option<Action> {
    let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
    if ctrl && matches!(key.code, KeyCode::Char('c' | 'C')) {
        return Some(Action::Quit);
    }
    if app.typing() {
        return Some(match key.code {
            KeyCode::Enter => Action::Enter,
            KeyCode::Esc => Action::Back,
            KeyCode::Backspace => Action::Backspace,
            KeyCode::Delete => Action::Delete,
            KeyCode::Left => Action::Left,
            KeyCode::Right => Action::Right,
            KeyCode::Home => Action::Home,
            KeyCode::End => Action::End,
            KeyCode::Char(c) if !ctrl => Action::Type(c),
            _ => return None,
        });
    }
    if let Some(Popup::Overwrite { .. }) = app.popup {
        return match key.code {
            KeyCode::Char('y' | 'Y') => Some(Action::Yes),
            KeyCode::Char('n' | 'N') | KeyCode::Esc => Some(Action::No),
            KeyCode::Char('q') => Some(Action::Quit),
            _ => None,
        };
    }
    Some(match key.code {
        KeyCode::Char('q') => Action::Quit,
        KeyCode::Char('?') => Action::ToggleHelp,
        KeyCode::Esc => Action::Back,
        KeyCode::Char(c @ '1'..='5') => Action::GoTab(Tab::at(c as usize - '1' as usize)),
        KeyCode::Tab => Action::NextTab,
        KeyCode::BackTab => Action::PrevTab,
        KeyCode::Up | KeyCode::Char('k') => Action::Up,
        KeyCode::Down | KeyCode::Char('j') => Action::Down,
        KeyCode::Left | KeyCode::Char('h') => Action::Left,
        KeyCode::Right | KeyCode::Char('l') => Action::Right,
        KeyCode::PageUp => Action::PageUp,
        KeyCode::PageDown => Action::PageDown,
        KeyCode::Home | KeyCode::Char('g') => Action::Home,
        KeyCode::End | KeyCode::Char('G') => Action::End,
        KeyCode::Enter => Action::Enter,
        KeyCode::Char('+' | '=') => Action::Increase,
        KeyCode::Char('-' | '_') => Action::Decrease,
        KeyCode::Char(' ') => Action::TogglePlay,
        KeyCode::Char('c') => Action::Cancel,
        KeyCode::Char('p') => Action::Presets,
        KeyCode::Char('s') => Action::Save,
        KeyCode::Char('r') => Action::Reset,
        _ => return None,
    })
}

/// Every key, for the help popup: (keys, what they do).
pub const HELP: [(&str, &str); 22] = [
    ("q", "quit (Esc first closes a popup or cancels an edit)"),
    ("Ctrl-C", "quit, always"),
    ("?", "show or hide this help"),
    ("1 … 5", "Parameters, Modes, Frequencies, Response, Peaks"),
    ("Tab / Shift-Tab", "next / previous tab"),
    ("↑↓ or j k", "move between rows, scroll tables"),
    (
        "←/→ or h l",
        "SI ↔ Π column; scrub time; change swept parameter",
    ),
    ("PgUp PgDn g G", "move by a page, to the start, to the end"),
    ("Enter", "edit the value (Enter again applies it)"),
    ("Esc", "cancel the edit, close the popup, cancel the run"),
    ("+ / -", "step the value (×1.1, ±0.01 for ratios, ±1 modes)"),
    ("Backspace Del", "change the value in place while editing"),
    ("p", "preset picker (embedded and user presets), any tab"),
    ("s", "save as a user preset (asks before overwriting)"),
    ("r", "reset the parameters to the preset"),
    ("space", "Response: play / pause the rail animation"),
    ("Enter", "Response, Peaks: compute again"),
    ("c", "Response, Peaks: cancel the computation"),
    ("y / n", "answer a question"),
    ("", ""),
    (
        "Charts",
        "exact solid, MSE dotted; block = current scenario",
    ),
    ("Stale", "results for older parameters, until recomputed"),
];
