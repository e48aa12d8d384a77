//! A map's heat map as SVG: the magnitude of the MSE error of one peak,
//! |(MSE − exact)/exact| in per cent, over the grid of the two parameters
//! (each axis linear or in decades), a colour bar, and the contour where the
//! error crosses 10 % (`study::contour`, on the same plotted coordinates).

use plotters::prelude::*;

use super::contour::contour_segments;
use super::grid::{GridPoint, GridSpec, PeakGrid};
use super::svg::{S, cartesian, draw_error, font, shrink, tick_label};
use crate::error::{Error, Result};
use crate::report;

/// The error level the contour marks, as a fraction.
pub const CONTOUR_LEVEL: f64 = 0.10;

/// Which peak's MSE error a map shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapField {
    /// `beam_displacement_peak`.
    BeamDisplacement,
    /// `contact_displacement_peak`.
    ContactDisplacement,
    /// `midspan_displacement_peak`.
    MidspanDisplacement,
    /// `oscillator_acceleration_peak`.
    OscillatorAcceleration,
}

impl MapField {
    /// Every peak, in the contract's order.
    pub const ALL: [MapField; 4] = [
        MapField::BeamDisplacement,
        MapField::ContactDisplacement,
        MapField::MidspanDisplacement,
        MapField::OscillatorAcceleration,
    ];

    /// The peak's JSON name.
    pub fn name(self) -> &'static str {
        match self {
            MapField::BeamDisplacement => "beam_displacement_peak",
            MapField::ContactDisplacement => "contact_displacement_peak",
            MapField::MidspanDisplacement => "midspan_displacement_peak",
            MapField::OscillatorAcceleration => "oscillator_acceleration_peak",
        }
    }

    /// The point's signed MSE error of this peak, when both methods ran.
    pub fn of(self, p: &GridPoint) -> Option<f64> {
        let e = p.mse_error.as_ref()?;
        match self {
            MapField::BeamDisplacement => Some(e.beam_displacement_peak),
            MapField::ContactDisplacement => Some(e.contact_displacement_peak),
            MapField::MidspanDisplacement => Some(e.midspan_displacement_peak),
            MapField::OscillatorAcceleration => e.oscillator_acceleration_peak,
        }
    }
}

/// A perceptually ordered colour for t in 0 … 1 (viridis, by linear
/// interpolation between eight of its samples).
pub fn colour(t: f64) -> RGBColor {
    #[rustfmt::skip]
    const STOPS: [(u8, u8, u8); 8] = [
        (68, 1, 84), (70, 50, 127), (54, 92, 141), (39, 127, 142),
        (31, 161, 135), (74, 193, 109), (160, 218, 57), (253, 231, 37),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let f = t * (STOPS.len() - 1) as f64;
    let i = (f.floor() as usize).min(STOPS.len() - 2);
    let w = f - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + w * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The edges of the cells around sorted centres: midpoints, and the ends
/// half a spacing out (one centre: ±0.5).
fn edges(c: &[f64]) -> Vec<f64> {
    if c.len() == 1 {
        return vec![c[0] - 0.5, c[0] + 0.5];
    }
    let mut e = vec![c[0] - (c[1] - c[0]) / 2.0];
    e.extend(c.windows(2).map(|w| (w[0] + w[1]) / 2.0));
    let n = c.len();
    e.push(c[n - 1] + (c[n - 1] - c[n - 2]) / 2.0);
    e
}

/// The plotted coordinates of a whole map (ascending, in log10 on a log
/// axis) and `field`'s |MSE error| on them, row-major with y outer.
fn ordered_cells(
    spec: &GridSpec,
    grid: &PeakGrid,
    field: MapField,
) -> Result<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let xs_raw = spec.x.values()?;
    let ys_raw = spec.y.values()?;
    if grid.points.len() != xs_raw.len() * ys_raw.len() {
        return Err(Error::invalid(
            "map.points",
            grid.points.len(),
            format!(
                "the {} points of the whole map",
                xs_raw.len() * ys_raw.len()
            ),
        ));
    }
    let tx = |v: f64| if spec.x.log { v.log10() } else { v };
    let ty = |v: f64| if spec.y.log { v.log10() } else { v };
    // Plotted coordinates, ascending (a range may be given high to low).
    let mut xs: Vec<f64> = xs_raw.iter().map(|&v| tx(v)).collect();
    let mut ys: Vec<f64> = ys_raw.iter().map(|&v| ty(v)).collect();
    let (fx, fy) = (xs.len() > 1 && xs[0] > xs[1], ys.len() > 1 && ys[0] > ys[1]);
    let (nx, ny) = (xs.len(), ys.len());
    let mut z = vec![f64::NAN; nx * ny];
    for (k, p) in grid.points.iter().enumerate() {
        let (i, j) = (k % nx, k / nx);
        let i = if fx { nx - 1 - i } else { i };
        let j = if fy { ny - 1 - j } else { j };
        z[j * nx + i] = field.of(p).map_or(f64::NAN, f64::abs);
    }
    if fx {
        xs.reverse();
    }
    if fy {
        ys.reverse();
    }
    Ok((xs, ys, z))
}

/// The heat map of `field`'s |MSE error| over the whole map `grid` (its
/// points in `spec`'s order, second parameter outer).
pub fn heatmap_svg(spec: &GridSpec, grid: &PeakGrid, field: MapField) -> Result<String> {
    let (xs, ys, z) = ordered_cells(spec, grid, field)?;
    let (nx, ny) = (xs.len(), ys.len());
    let top = z
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let top = if top > 0.0 { top } else { 1.0 };
    let (ex, ey) = (edges(&xs), edges(&ys));
    let size = (760 * S, 560 * S);
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let (plot, bar) = root.split_horizontally(640 * S);
        let (a, b) = (ex[0], ex[nx]);
        let (c, d) = (ey[0], ey[ny]);
        let caption = format!(
            "|MSE error| of {} (%), {} × {}; white line: 10 %",
            field.name(),
            grid.param,
            grid.param2
        );
        let mut chart = cartesian(&plot, (&caption, 13), (a, b), (c, d))?;
        let x_fmt = tick_label(spec.x.log, b - a);
        let y_fmt = tick_label(spec.y.log, d - c);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&grid.param)
            .y_desc(&grid.param2)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .label_style(font(11))
            .axis_desc_style(font(12))
            .axis_style(ShapeStyle::from(&BLACK).stroke_width(S))
            .draw()
            .map_err(draw_error)?;
        let cells = (0..ny).flat_map(|j| (0..nx).map(move |i| (i, j)));
        chart
            .draw_series(cells.map(|(i, j)| {
                let v = z[j * nx + i];
                let fill = if v.is_finite() {
                    colour(v / top).filled()
                } else {
                    RGBColor(200, 200, 200).filled()
                };
                Rectangle::new([(ex[i], ey[j]), (ex[i + 1], ey[j + 1])], fill)
            }))
            .map_err(draw_error)?;
        let line = ShapeStyle::from(&WHITE).stroke_width(3 * S);
        for seg in contour_segments(&xs, &ys, &z, CONTOUR_LEVEL) {
            chart
                .draw_series(std::iter::once(PathElement::new(seg.to_vec(), line)))
                .map_err(draw_error)?;
        }
        draw_bar(&bar, top)?;
        root.present().map_err(draw_error)?;
    }
    // Cells meet edge to edge: drawn anti-aliased, each shared edge shows
    // a faint seam of the background, so rectangles are drawn crisp.
    Ok(shrink(&text, size).replace("<rect ", "<rect shape-rendering=\"crispEdges\" "))
}

/// The colour bar: 0 … `top` (a fraction) in per cent, with the 10 % level
/// marked when it is on the bar.
fn draw_bar(area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>, top: f64) -> Result<()> {
    let pct = 100.0 * top;
    let mut chart = ChartBuilder::on(area)
        .margin_top(40 * S)
        .margin_bottom(54 * S)
        .margin_right(50 * S)
        .y_label_area_size(10 * S)
        .right_y_label_area_size(46 * S)
        .build_cartesian_2d(0.0..1.0, 0.0..pct)
        .map_err(draw_error)?
        .set_secondary_coord(0.0..1.0, 0.0..pct);
    chart
        .configure_secondary_axes()
        .y_desc("|MSE error| (%)")
        .y_label_formatter(&|v: &f64| report::tick(*v, 3))
        .label_style(font(11))
        .axis_desc_style(font(12))
        .draw()
        .map_err(draw_error)?;
    let steps = 64;
    chart
        .draw_series((0..steps).map(|k| {
            let (lo, hi) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
            Rectangle::new(
                [(0.0, lo * pct), (1.0, hi * pct)],
                colour((lo + hi) / 2.0).filled(),
            )
        }))
        .map_err(draw_error)?;
    if CONTOUR_LEVEL <= top {
        let y = 100.0 * CONTOUR_LEVEL;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(0.0, y), (1.0, y)],
                ShapeStyle::from(&WHITE).stroke_width(3 * S),
            )))
            .map_err(draw_error)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::SweepSpec;

    #[test]
    fn the_colour_scale_runs_from_viridis_dark_to_yellow() {
        assert_eq!(colour(0.0), RGBColor(68, 1, 84));
        assert_eq!(colour(1.0), RGBColor(253, 231, 37));
        assert_eq!(colour(2.0), colour(1.0));
        assert_eq!(colour(f64::NAN), colour(0.0));
    }

    /// A 3 × 2 map drawn by hand: each cell is one crisp rectangle, the
    /// largest error in the scale's top colour, the smallest (0) in its
    /// bottom one, a cell without an error in grey.
    #[test]
    fn a_map_draws_each_cell_crisp_in_its_colour() {
        let spec = GridSpec {
            x: SweepSpec::new("pi9", (1e-3, 1e-1), 3, true),
            y: SweepSpec::new("pi7", (1.0, 2.0), 2, false),
        };
        let errors = [
            Some(0.0),
            Some(0.1),
            Some(0.2),
            Some(0.05),
            None,
            Some(-0.4),
        ];
        let points = errors
            .iter()
            .enumerate()
            .map(|(k, e)| GridPoint {
                value: k as f64,
                value2: 0.0,
                runs: crate::dynamics::ByMethod {
                    exact: None,
                    mse: None,
                },
                mse_error: e.map(|e| crate::dynamics::PeakErrors {
                    beam_displacement_peak: e,
                    contact_displacement_peak: e,
                    midspan_displacement_peak: e,
                    oscillator_acceleration_peak: None,
                }),
                convergence: None,
            })
            .collect();
        let grid = PeakGrid {
            param: "pi9".into(),
            param2: "pi7".into(),
            points,
        };
        let svg = heatmap_svg(&spec, &grid, MapField::BeamDisplacement).unwrap();
        let rects: Vec<&str> = svg.split("<rect ").skip(1).collect();
        assert!(
            rects
                .iter()
                .all(|r| r.starts_with("shape-rendering=\"crispEdges\""))
        );
        let fill = |c: RGBColor| format!("fill=\"#{:02X}{:02X}{:02X}\"", c.0, c.1, c.2);
        let cells = |c: RGBColor| rects.iter().filter(|r| r.contains(&fill(c))).count();
        // The largest |error| (0.4) and the smallest (0), each one cell (the
        // colour bar's segments take their mid-colours).
        assert_eq!(cells(colour(1.0)), 1);
        assert_eq!(cells(colour(0.0)), 1);
        assert_eq!(cells(RGBColor(200, 200, 200)), 1);
    }

    #[test]
    fn cell_edges_lie_halfway_between_centres() {
        assert_eq!(edges(&[0.0, 1.0, 3.0]), vec![-0.5, 0.5, 2.0, 4.0]);
        assert_eq!(edges(&[2.0]), vec![1.5, 2.5]);
    }
}
