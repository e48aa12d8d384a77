//! A one-line text input as popups and forms draw it.

use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};

use super::super::editor::Editor;
use super::super::theme::{Theme, Tone};

/// An input line: a fresh value selected, else the cursor reversed.
pub fn input_line(t: &Theme, label: &str, e: &Editor) -> Line<'static> {
    let mut spans = vec![t.span(label, Tone::Dim)];
    if e.fresh {
        spans.push(Span::styled(e.text.clone(), t.selected()));
        return Line::from(spans);
    }
    let (before, under, after) = e.parts();
    let under = if under.is_empty() {
        " ".to_string()
    } else {
        under
    };
    let edited = t.style(Tone::Accent).add_modifier(Modifier::UNDERLINED);
    spans.push(Span::styled(before, edited));
    spans.push(Span::styled(
        under,
        Style::default().add_modifier(Modifier::REVERSED),
    ));
    spans.push(Span::styled(after, edited));
    Line::from(spans)
}
