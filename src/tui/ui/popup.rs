//! Popups drawn over the tabs: the help (every key), the preset picker, the
//! save dialog and the overwrite question.

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Wrap};

use super::super::action::HELP;
use super::super::app::{App, Popup};
use super::super::theme::{Theme, Tone};

/// Draw the open popup, if any.
pub fn draw(frame: &mut Frame, area: Rect, app: &App) {
    let t = &app.theme;
    match &app.popup {
        None => {}
        Some(Popup::Help) => help(frame, area, t),
        Some(Popup::Presets {
            items,
            selected,
            note,
        }) => {
            let mut lines = Vec::new();
            let width = area.width.saturating_sub(8).min(100) as usize;
            for (i, item) in items.iter().enumerate() {
                let tag = if item.user { "user" } else { "embedded" };
                let text = format!(" {:<16} {:<9} {}", item.name, tag, item.description);
                let text: String = t
                    .text(&text)
                    .chars()
                    .take(width.saturating_sub(2))
                    .collect();
                lines.push(if i == *selected {
                    Line::from(Span::styled(text, t.selected()))
                } else {
                    Line::from(t.span(&text, Tone::Normal))
                });
            }
            if let Some(n) = note {
                lines.push(Line::from(t.span(n, Tone::Error)));
            }
            lines.push(Line::from(""));
            lines.push(Line::from(
                t.span(" ↑↓ choose  Enter load  Esc close", Tone::Dim),
            ));
            boxed(frame, area, t, " presets ", lines, width as u16);
        }
        Some(Popup::Save { editor, error }) => {
            let (before, under, after) = editor.parts();
            let input = if editor.fresh {
                Line::from(vec![
                    t.span(" name: ", Tone::Dim),
                    Span::styled(editor.text.clone(), t.selected()),
                ])
            } else {
                Line::from(vec![
                    t.span(" name: ", Tone::Dim),
                    Span::raw(before),
                    Span::styled(
                        if under.is_empty() { " ".into() } else { under },
                        ratatui::style::Style::default()
                            .add_modifier(ratatui::style::Modifier::REVERSED),
                    ),
                    Span::raw(after),
                ])
            };
            let mut lines = vec![
                Line::from(t.span(
                    " Save the scenario as a user preset (in your config directory).",
                    Tone::Normal,
                )),
                Line::from(""),
                input,
                Line::from(""),
            ];
            if let Some(e) = error {
                lines.push(Line::from(t.span(&format!(" {e}"), Tone::Error)));
            }
            lines.push(Line::from(t.span(" Enter save  Esc cancel", Tone::Dim)));
            boxed(frame, area, t, " save preset ", lines, 70);
        }
        Some(Popup::Overwrite { name }) => {
            let lines = vec![
                Line::from(t.span(
                    &format!(" The user preset {name} exists already."),
                    Tone::Normal,
                )),
                Line::from(t.span(" Overwrite it? y = yes, n or Esc = no", Tone::Accent)),
            ];
            boxed(frame, area, t, " overwrite? ", lines, 60);
        }
    }
}

fn boxed(
    frame: &mut Frame,
    area: Rect,
    t: &Theme,
    title: &str,
    lines: Vec<Line<'static>>,
    width: u16,
) {
    let height = (lines.len() as u16 + 2).min(area.height);
    let rect = area.centered(
        Constraint::Length(width.min(area.width)),
        Constraint::Length(height),
    );
    frame.render_widget(Clear, rect);
    let block = t.block(Line::from(t.span(title, Tone::Accent)));
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(block),
        rect,
    );
}

fn help(frame: &mut Frame, area: Rect, t: &Theme) {
    let key_width = HELP
        .iter()
        .map(|(k, _)| k.chars().count())
        .max()
        .unwrap_or(8)
        + 2;
    let lines: Vec<Line<'static>> = HELP
        .iter()
        .map(|(k, what)| {
            let key = format!(" {:<w$}", t.text(k), w = key_width);
            Line::from(vec![t.span(&key, Tone::Accent), t.span(what, Tone::Normal)])
        })
        .collect();
    boxed(
        frame,
        area,
        t,
        " help: every key (? or Esc closes) ",
        lines,
        78,
    );
}
