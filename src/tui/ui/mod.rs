//! Drawing: a pure function of the app's state. The tab bar, the tab's body
//! (one module per tab), the status bar and any popup; "terminal too small"
//! below 80×24; with `--ascii` every glyph left non-ASCII is replaced last.

pub mod chart;
mod frequencies;
mod modes;
mod parameters;
mod peaks;
mod popup;
mod response;

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Wrap};

use super::app::{App, LaneState, LaneStatus, Request, Tab};
use super::theme::{Theme, Tone};

/// The smallest terminal the UI lays out in.
pub const MIN_WIDTH: u16 = 80;
/// The smallest terminal the UI lays out in.
pub const MIN_HEIGHT: u16 = 24;

/// Draw the whole frame.
pub fn draw(frame: &mut Frame, app: &App) {
    let area = frame.area();
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area, &app.theme);
    } else {
        let [header, body, footer] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Min(0),
            Constraint::Length(1),
        ])
        .areas(area);
        tab_bar(frame, header, app);
        match app.tab {
            Tab::Parameters => parameters::draw(frame, body, app),
            Tab::Modes => modes::draw(frame, body, app),
            Tab::Frequencies => frequencies::draw(frame, body, app),
            Tab::Response => response::draw(frame, body, app),
            Tab::Peaks => peaks::draw(frame, body, app),
        }
        failure_panel(frame, body, app);
        status_bar(frame, footer, app);
        popup::draw(frame, area, app);
    }
    app.theme.finish(frame.buffer_mut());
}

fn too_small(frame: &mut Frame, area: Rect, theme: &Theme) {
    let lines = vec![
        Line::from(theme.span("terminal too small", Tone::Error)),
        Line::from(theme.span(
            &format!(
                "railvib needs at least {MIN_WIDTH}×{MIN_HEIGHT}; this one is {}×{}",
                area.width, area.height
            ),
            Tone::Normal,
        )),
        Line::from(theme.span("enlarge it, or press q to quit", Tone::Dim)),
    ];
    let top = area.height.saturating_sub(lines.len() as u16) / 2;
    let rect = Rect {
        y: area.y + top,
        height: area.height - top,
        ..area
    };
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(Wrap { trim: true })
            .alignment(ratatui::layout::Alignment::Center),
        rect,
    );
}

fn tab_bar(frame: &mut Frame, area: Rect, app: &App) {
    let t = &app.theme;
    let mut spans = vec![t.span(" railvib ", Tone::Accent)];
    for tab in Tab::ALL {
        spans.push(t.span(t.glyph("│", "|"), Tone::Dim));
        let label = format!(" {} {} ", tab.index() + 1, tab.title());
        if tab == app.tab {
            spans.push(Span::styled(label, t.selected()));
        } else {
            spans.push(t.span(&label, Tone::Normal));
        }
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// The current tab's failed job, if any: its whole message, wrapped, over the
/// lower part of the tab (the one-line status above it is cut at the width).
fn failure_panel(frame: &mut Frame, body: Rect, app: &App) {
    let failed = match app.tab {
        Tab::Parameters => None,
        Tab::Modes => failure(&app.modes.status),
        Tab::Frequencies => failure(&app.frequencies.status),
        Tab::Response => failure(&app.response.status),
        Tab::Peaks => failure(&app.peaks.status),
    };
    let Some(message) = failed else { return };
    let t = &app.theme;
    let height = 7.min(body.height);
    let area = Rect {
        x: body.x + 2,
        y: body.y + body.height.saturating_sub(height + 1),
        width: body.width.saturating_sub(4),
        height,
    };
    let text = vec![
        Line::from(t.span(message, Tone::Error)),
        Line::from(t.span(
            "Fix the value on the Parameters tab (1); the charts behind show the last good result.",
            Tone::Dim,
        )),
    ];
    frame.render_widget(ratatui::widgets::Clear, area);
    frame.render_widget(
        Paragraph::new(text)
            .wrap(Wrap { trim: true })
            .block(t.block(" failed ")),
        area,
    );
}

fn failure(status: &LaneStatus) -> Option<&str> {
    match status {
        LaneStatus::Failed(msg) => Some(msg.as_str()),
        _ => None,
    }
}

fn status_bar(frame: &mut Frame, area: Rect, app: &App) {
    let t = &app.theme;
    let mut spans = vec![
        t.span(" preset ", Tone::Dim),
        t.span(&app.preset.name, Tone::Accent),
    ];
    if app.modified() {
        spans.push(t.span(" (modified)", Tone::Stale));
    }
    spans.push(t.span("  ", Tone::Dim));
    match &app.notice {
        Some(n) => spans.push(t.span(&n.text, if n.error { Tone::Error } else { Tone::Good })),
        None => spans.push(t.span("? help  q quit  1-5 tabs", Tone::Dim)),
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// One line saying what a lane is doing: a gauge while it works, "stale"
/// when its data answers older parameters, the error when it failed.
pub fn lane_line<T>(
    theme: &Theme,
    lane: &LaneState<T>,
    current: Request,
    what: &str,
) -> Line<'static> {
    let stale = lane.stale(current);
    let mut spans = Vec::new();
    match &lane.status {
        LaneStatus::Idle => spans.push(theme.span(&format!("{what}: not computed yet"), Tone::Dim)),
        LaneStatus::Working => {
            spans.push(theme.span(&format!("{what}: computing "), Tone::Accent));
            spans.push(gauge(theme, lane.progress, 20));
            spans.push(theme.span(
                &format!(" {:>3.0}%  c cancels", 100.0 * lane.progress),
                Tone::Dim,
            ));
        }
        LaneStatus::Done if !stale => {
            spans.push(theme.span(
                &format!("{} {what}: up to date", theme.glyph("✓", "ok")),
                Tone::Good,
            ));
        }
        LaneStatus::Done => spans.push(theme.span(&format!("{what}: done"), Tone::Good)),
        LaneStatus::Cancelled => spans.push(theme.span(
            &format!("{what}: cancelled, Enter computes again"),
            Tone::Stale,
        )),
        LaneStatus::Failed(msg) => {
            spans.push(theme.span(
                &format!("{} {what} failed: {msg}", theme.glyph("✗", "x")),
                Tone::Error,
            ));
        }
    }
    let failed_over_data = matches!(lane.status, LaneStatus::Failed(_)) && lane.data.is_some();
    if stale || failed_over_data {
        spans.push(theme.span("  [stale: for older parameters]", Tone::Stale));
    }
    Line::from(spans)
}

/// A text gauge `██████░░░░` (or `######----`).
pub fn gauge(theme: &Theme, fraction: f64, width: usize) -> Span<'static> {
    let filled = ((fraction.clamp(0.0, 1.0) * width as f64).round() as usize).min(width);
    let (on, off) = if theme.ascii {
        ("#", "-")
    } else {
        ("█", "░")
    };
    Span::styled(
        format!("{}{}", on.repeat(filled), off.repeat(width - filled)),
        theme.style(Tone::Exact),
    )
}

/// The legend line for exact vs MSE charts; `marker` says what the marker
/// is, `line` whether it is drawn as a vertical line (else a block).
pub fn method_legend(theme: &Theme, marker: &str, line: bool) -> Vec<Span<'static>> {
    let (solid, dotted, block) = match (theme.ascii, line) {
        (true, false) => ("*", "o", "#"),
        (true, true) => ("*", "o", "|"),
        (false, false) => ("⣿", "•", "█"),
        (false, true) => ("⣿", "•", "⡇"),
    };
    vec![
        theme.span(solid, Tone::Exact),
        theme.span(" exact  ", Tone::Normal),
        theme.span(dotted, Tone::Mse),
        theme.span(" MSE  ", Tone::Normal),
        theme.span(block, Tone::Marker),
        theme.span(&format!(" {marker}"), Tone::Normal),
    ]
}
