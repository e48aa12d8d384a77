//! Chart data: a study is panels, a panel is series of (x, y) points. The CLI
//! prints these as JSON or CSV and draws them as SVG; the TUI charts the same.

use serde::{Deserialize, Serialize};

/// How a series is drawn: the paper draws exact solid and MSE dashed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LineStyle {
    /// Continuous line.
    Solid,
    /// Dashed line.
    Dashed,
}

/// One curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// Solid or dashed.
    pub style: LineStyle,
    /// Which colour of the palette (series of one mode share it).
    pub colour: usize,
}

/// One chart.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Panel {
    /// Title above the chart.
    pub title: String,
    /// x-axis label with units, or "(dimensionless)".
    pub x_label: String,
    /// y-axis label with units, or "(dimensionless)".
    pub y_label: String,
    /// Logarithmic x axis.
    pub x_log: bool,
    /// The curves.
    pub series: Vec<Series>,
}

/// A figure: several panels (`study` JSON contract).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Study {
    /// Its name, e.g. "fig5".
    pub study: String,
    /// What it shows.
    pub caption: String,
    /// The panels in reading order.
    pub panels: Vec<Panel>,
}

impl Panel {
    /// (min, max) of x and of y over every finite point, if any.
    pub fn bounds(&self) -> Option<((f64, f64), (f64, f64))> {
        let mut b: Option<((f64, f64), (f64, f64))> = None;
        for s in &self.series {
            for (&x, &y) in s.x.iter().zip(&s.y) {
                if !(x.is_finite() && y.is_finite()) || (self.x_log && x <= 0.0) {
                    continue;
                }
                let ((x0, x1), (y0, y1)) = b.unwrap_or(((x, x), (y, y)));
                b = Some(((x0.min(x), x1.max(x)), (y0.min(y), y1.max(y))));
            }
        }
        b
    }
}

impl Study {
    /// Every point as CSV rows: panel, series, x, y.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("panel,series,x,y\n");
        for p in &self.panels {
            for s in &p.series {
                for (x, y) in s.x.iter().zip(&s.y) {
                    out.push_str(&format!(
                        "{},{},{x:e},{y:e}\n",
                        csv_field(&p.title),
                        csv_field(&s.label)
                    ));
                }
            }
        }
        out
    }
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}
