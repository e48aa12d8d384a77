//! The receptance as a figure: log₁₀ of the magnitude and the phase against
//! frequency, exact solid and MSE dashed (docs/THEORY.md §7.1).

use super::figure::{LineStyle, Panel, Series, Study};
use crate::modal::{Compliance, ReceptancePoint};

/// Two panels, magnitude (as log₁₀ of m/N) and phase, of `points`.
pub fn receptance_study(points: &[ReceptancePoint], caption: &str, log_axis: bool) -> Study {
    let x: Vec<f64> = points.iter().map(|p| p.frequency_hz).collect();
    // One panel of a per-point value, exact solid and MSE dashed.
    let panel = |title: &str, y_label: &str, value: &dyn Fn(&Compliance) -> f64| {
        let series = |label: &str, mse: bool, style, colour| Series {
            label: label.into(),
            x: x.clone(),
            y: points
                .iter()
                .map(|p| value(if mse { &p.mse } else { &p.exact }))
                .collect(),
            style,
            colour,
        };
        Panel {
            title: title.into(),
            x_label: "frequency (Hz)".into(),
            y_label: y_label.into(),
            x_log: log_axis,
            series: vec![
                series("exact K*(ω)", false, LineStyle::Solid, 0),
                series("MSE", true, LineStyle::Dashed, 1),
            ],
        }
    };
    Study {
        study: "receptance".into(),
        caption: caption.into(),
        panels: vec![
            panel("magnitude |u/F|", "log10 of |u/F| in m/N", &|c| {
                c.magnitude_m_per_n.log10()
            }),
            panel("phase of u/F", "phase (degrees)", &|c| c.phase_deg),
        ],
    }
}
