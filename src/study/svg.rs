//! A study as one SVG figure (plotters' pure-Rust SVG backend, no font
//! libraries): a grid of panels, axes labelled with units or "(dimensionless)",
//! decade labels on log axes, a legend, solid and dashed lines.

use plotters::prelude::*;

use super::figure::{LineStyle, Panel, Study};
use crate::error::{Error, Result};

const PANEL_W: u32 = 620;
const PANEL_H: u32 = 430;
const HEADER_H: u32 = 40;

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
];

fn draw_error<E: std::fmt::Debug>(e: E) -> Error {
    Error::Io {
        path: "(svg)".into(),
        message: format!("drawing failed: {e:?}"),
    }
}

/// Render the study as SVG text.
pub fn study_svg(study: &Study) -> Result<String> {
    let columns = if study.panels.len() > 1 { 2 } else { 1 };
    let rows = study.panels.len().div_ceil(columns).max(1);
    let size = (PANEL_W * columns as u32, HEADER_H + PANEL_H * rows as u32);
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (header, body) = root.split_vertically(HEADER_H);
        header
            .draw_text(
                &format!("railvib {} — {}", study.study, study.caption),
                &("sans-serif", 16).into_font().color(&BLACK),
                (10, 12),
            )
            .map_err(draw_error)?;
        let areas = body.split_evenly((rows, columns));
        for (panel, area) in study.panels.iter().zip(areas.iter()) {
            draw_panel(panel, area)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(text)
}

fn decade_label(v: &f64) -> String {
    let p = 10f64.powf(*v);
    if (v - v.round()).abs() < 1e-9 {
        format!("1e{}", v.round() as i32)
    } else {
        format!("{p:.2e}")
    }
}

fn plain_label(v: &f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-2..1e4).contains(&a) {
        format!("{v:.2e}")
    } else {
        format!("{v:.3}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    }
}

/// Where the legend hides the fewest curve points: upper, middle or lower,
/// at the right or the left of the plot (it covers about 45 % of the width
/// and half the height).
fn legend_corner(
    panel: &Panel,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    tx: &dyn Fn(f64) -> f64,
) -> SeriesLabelPosition {
    use SeriesLabelPosition as P;
    // (position, right side, vertical band as fractions of the height from the bottom)
    let places = [
        (P::UpperRight, true, (0.5, 1.0)),
        (P::MiddleRight, true, (0.25, 0.75)),
        (P::LowerRight, true, (0.0, 0.5)),
        (P::UpperLeft, false, (0.5, 1.0)),
        (P::MiddleLeft, false, (0.25, 0.75)),
        (P::LowerLeft, false, (0.0, 0.5)),
    ];
    let wx = 0.45 * (x1 - x0);
    let count = |right: bool, (lo, hi): (f64, f64)| {
        panel
            .series
            .iter()
            .flat_map(|s| s.x.iter().zip(&s.y))
            .filter(|(x, y)| x.is_finite() && y.is_finite() && (!panel.x_log || **x > 0.0))
            .filter(|(x, y)| {
                let xv = tx(**x);
                let in_x = if right { xv >= x1 - wx } else { xv <= x0 + wx };
                let f = (**y - y0) / (y1 - y0);
                in_x && f >= lo && f <= hi
            })
            .count()
    };
    places
        .into_iter()
        .min_by_key(|&(_, right, band)| count(right, band))
        .map_or(P::UpperRight, |(p, _, _)| p)
}

fn draw_panel(
    panel: &Panel,
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
) -> Result<()> {
    let Some(((x0, x1), (y0, y1))) = panel.bounds() else {
        return Ok(());
    };
    let tx = |x: f64| if panel.x_log { x.log10() } else { x };
    let (mut a, mut b) = (tx(x0), tx(x1));
    if a == b {
        a -= 0.5;
        b += 0.5;
    }
    let pad = 0.06 * (y1 - y0).abs().max(1e-300);
    let (c, d) = if y0 == y1 {
        (y0 - 1.0, y1 + 1.0)
    } else {
        (y0 - pad, y1 + pad)
    };
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 15))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(70)
        .build_cartesian_2d(a..b, c..d)
        .map_err(draw_error)?;
    let x_fmt: &dyn Fn(&f64) -> String = if panel.x_log {
        &decade_label
    } else {
        &plain_label
    };
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .x_label_formatter(x_fmt)
        .y_label_formatter(&plain_label)
        .x_labels(if panel.x_log {
            ((b - a).ceil() as usize + 1).max(2)
        } else {
            6
        })
        .y_labels(6)
        .label_style(("sans-serif", 11))
        .axis_desc_style(("sans-serif", 12))
        .draw()
        .map_err(draw_error)?;
    for s in &panel.series {
        let colour = PALETTE[s.colour % PALETTE.len()];
        let points: Vec<(f64, f64)> =
            s.x.iter()
                .zip(&s.y)
                .filter(|(x, y)| x.is_finite() && y.is_finite() && (!panel.x_log || **x > 0.0))
                .map(|(&x, &y)| (tx(x), y))
                .collect();
        let style = ShapeStyle::from(&colour).stroke_width(2);
        let anno = match s.style {
            LineStyle::Solid => chart
                .draw_series(LineSeries::new(points, style))
                .map_err(draw_error)?,
            LineStyle::Dashed => chart
                .draw_series(DashedLineSeries::new(points, 7, 5, style))
                .map_err(draw_error)?,
        };
        let dashed = s.style == LineStyle::Dashed;
        anno.label(&s.label).legend(move |(x, y)| {
            let end = if dashed { x + 8 } else { x + 20 };
            PathElement::new(
                vec![(x, y), (end, y)],
                ShapeStyle::from(&colour).stroke_width(2),
            )
        });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .label_font(("sans-serif", 10))
        .position(legend_corner(panel, (a, b), (c, d), &tx))
        .draw()
        .map_err(draw_error)?;
    Ok(())
}
