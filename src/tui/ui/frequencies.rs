//! The Frequencies tab: ω_i T0 and ω̃_i T0 against Π1, ω̃_i T0 and ζ̃_i
//! against Π9 on a log axis with decade labels; the current scenario marked
//! on every curve.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Wrap};

use super::super::app::App;
use super::super::format;
use super::super::jobs::{Lane, ModalSweep};
use super::super::theme::{Theme, Tone};
use super::chart::{self, Curve, Look, Plot};

fn plot(t: &Theme, title: &str, sweep: &ModalSweep, x_log: bool, y_log: bool) -> Plot {
    let mut p = Plot::new(format!(" {} ", t.text(title)));
    p.x_log = x_log;
    p.y_log = y_log;
    for (i, c) in sweep.curves.iter().enumerate() {
        let digit = char::from_digit((i as u32 + 1) % 10, 10).unwrap_or('*');
        p.curves
            .push(Curve::new(c.clone(), Look::Solid, t.mode_style(i)).with_glyph(digit));
    }
    p.curves.push(Curve::new(
        sweep.markers.clone(),
        Look::Points,
        t.style(Tone::Marker),
    ));
    p
}

/// Draw the tab.
pub fn draw(frame: &mut Frame, area: Rect, app: &App) {
    let t = &app.theme;
    let current = app.current_request(Lane::Frequencies);
    let [status, legend, grid] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(1),
        Constraint::Min(8),
    ])
    .areas(area);
    frame.render_widget(
        Paragraph::new(super::lane_line(
            t,
            &app.frequencies,
            current,
            "frequencies",
        )),
        status,
    );
    let Some(data) = &app.frequencies.data else {
        return;
    };
    let d = &data.value;
    let mut spans = vec![t.span(
        &format!(" first 6 modes ({}): ", d.boundary.short()),
        Tone::Dim,
    )];
    for i in 0..6 {
        spans.push(ratatui::text::Span::styled(
            format!("{} ", i + 1),
            t.mode_style(i),
        ));
    }
    spans.push(t.span(t.glyph(" █", " #"), Tone::Marker));
    spans.push(t.span(
        &format!(
            " current Π1 = {}, Π9 = {}",
            format::num(d.pi1),
            format::num(d.pi9)
        ),
        Tone::Normal,
    ));
    frame.render_widget(Paragraph::new(Line::from(spans)), legend);

    let rows = Layout::vertical([Constraint::Ratio(1, 2); 2]).split(grid);
    let top = Layout::horizontal([Constraint::Ratio(1, 2); 2]).split(rows[0]);
    let bottom = Layout::horizontal([Constraint::Ratio(1, 2); 2]).split(rows[1]);
    chart::render(
        frame,
        top[0],
        &plot(
            t,
            "ω_i T0 (log) against Π1 = L_b/L0",
            &d.omega_pi1,
            false,
            true,
        ),
        t,
    );
    chart::render(
        frame,
        top[1],
        &plot(
            t,
            "MSE ω̃_i T0 (log) against Π1",
            &d.mse_omega_pi1,
            false,
            true,
        ),
        t,
    );
    match &d.pi9_sweeps {
        Ok((omega, zeta)) => {
            chart::render(
                frame,
                bottom[0],
                &plot(t, "MSE ω̃_i T0 against Π9 = τ1/T0 (log)", omega, true, false),
                t,
            );
            chart::render(
                frame,
                bottom[1],
                &plot(t, "MSE ζ̃_i against Π9 = τ1/T0 (log)", zeta, true, false),
                t,
            );
        }
        Err(msg) => {
            let p = Paragraph::new(t.span(msg, Tone::Dim))
                .wrap(Wrap { trim: true })
                .block(t.block(Line::from(t.span(" against Π9 ", Tone::Accent))));
            frame.render_widget(p, rows[1]);
        }
    }
}
