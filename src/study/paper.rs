//! The paper's Section-6 figures (EQUATIONS.md §9), each one call, with the
//! paper's case (the `uic60-soft` preset: Π1 = 1, SS, Π3 = 0.380, Π4 = 14.9,
//! Π6 = 0.671, Π7 = 1.91e5, Π8 = 0.35 Π7, Π9 = 0.00336, 12 modes) and ranges.

use serde::{Deserialize, Serialize};

use super::charts::{Variant, modal_panels, mode_shapes, peak_panels};
use super::figure::Study;
use super::sweep::{SweepControl, SweepSpec, set_number};
use crate::dynamics::RunOptions;
use crate::error::{Error, Result};
use crate::model::pi::set_pi;
use crate::model::preset::load_preset;
use crate::model::{Boundary, Scenario};

/// The paper's figures that railvib reproduces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Figure {
    /// Mode shapes SS vs CC; ω T0, ω̃ T0, ζ̃ against Π1.
    Fig4,
    /// ω̃ T0 and ζ̃ against Π9, soft and stiff foundation.
    Fig5,
    /// Peaks against the number of modes.
    Fig6,
    /// Peaks against Π3 (mass).
    Fig7,
    /// Peaks against Π4 (vehicle frequency).
    Fig8,
    /// Peaks against Π7 (equilibrium modulus), Π8 = 0.35 Π7.
    Fig9,
    /// Peaks against Π9 (relaxation time).
    Fig10,
}

impl Figure {
    /// All figures in order.
    pub const ALL: [Figure; 7] = [
        Figure::Fig4,
        Figure::Fig5,
        Figure::Fig6,
        Figure::Fig7,
        Figure::Fig8,
        Figure::Fig9,
        Figure::Fig10,
    ];

    /// "fig4" … "fig10".
    pub fn name(self) -> &'static str {
        match self {
            Figure::Fig4 => "fig4",
            Figure::Fig5 => "fig5",
            Figure::Fig6 => "fig6",
            Figure::Fig7 => "fig7",
            Figure::Fig8 => "fig8",
            Figure::Fig9 => "fig9",
            Figure::Fig10 => "fig10",
        }
    }

    /// Parse "fig4" … "fig10".
    pub fn parse(name: &str) -> Result<Figure> {
        Figure::ALL
            .into_iter()
            .find(|f| f.name() == name)
            .ok_or_else(|| {
                Error::invalid(
                    "study",
                    format!("{name:?}"),
                    "one of fig4, fig5, fig6, fig7, fig8, fig9, fig10",
                )
            })
    }
}

/// The paper's ranges.
pub mod ranges {
    /// Π1: 5 … 40 m of UIC60.
    pub const PI1: (f64, f64) = (0.230, 1.84);
    /// Π3: 100 … 500 kg.
    pub const PI3: (f64, f64) = (0.0761, 0.380);
    /// Π4: 5 … 25 rad/s.
    pub const PI4: (f64, f64) = (7.45, 37.3);
    /// Π7: soft … stiff foundation.
    pub const PI7: (f64, f64) = (1.91e5, 1.30e6);
    /// Π9: τ1 = 1 ms … 1 s.
    pub const PI9: (f64, f64) = (6.71e-4, 0.671);
    /// K1/K0 of the paper (Π8 = 0.35 Π7).
    pub const K1_OVER_K0: f64 = 0.35;
    /// Modes for the convergence study.
    pub const MODES: (usize, usize) = (1, 20);
}

/// The paper's §6.4 case.
pub fn paper_case() -> Scenario {
    load_preset("uic60-soft").expect("the embedded uic60-soft preset is valid")
}

/// The same case on the stiff foundation (Π7 = 1.30e6, Π8 = 0.35 Π7).
pub fn paper_case_stiff() -> Result<Scenario> {
    let mut s = paper_case();
    set_foundation(&mut s, ranges::PI7.1)?;
    Ok(s)
}

/// Π7 with Π8 = 0.35 Π7, as the paper holds K1/K0 fixed (its Fig. 9).
pub fn set_foundation(s: &mut Scenario, pi7: f64) -> Result<()> {
    set_pi(s, 7, pi7)?;
    set_pi(s, 8, ranges::K1_OVER_K0 * pi7)
}

/// Compute a figure (peak studies run in parallel, with `options`' scheme).
pub fn study(
    figure: Figure,
    options: &RunOptions,
    max_total_steps: usize,
    control: SweepControl<'_>,
) -> Result<Study> {
    let base = paper_case();
    let peaks = |apply: &(dyn Fn(&mut Scenario, f64) -> Result<()> + Sync),
                 values: Vec<f64>,
                 label: &str,
                 log: bool| {
        peak_panels(
            &base,
            apply,
            &values,
            label,
            log,
            options,
            max_total_steps,
            control,
        )
        .map(|(_, panels)| panels.to_vec())
    };
    let (caption, panels) = match figure {
        Figure::Fig4 => {
            let values = SweepSpec::range("pi1", ranges::PI1, 41, false)?;
            let variants = [
                Variant {
                    label: "SS",
                    scenario: base.clone(),
                },
                Variant {
                    label: "CC",
                    scenario: {
                        let mut s = base.clone();
                        s.beam.boundary = Boundary::ClampedClamped;
                        s
                    },
                },
            ];
            let mut panels = vec![mode_shapes(
                &base,
                &[Boundary::SimplySupported, Boundary::ClampedClamped],
                6,
            )];
            panels.extend(modal_panels(
                &variants,
                "pi1",
                "Π1 = L_b/L0",
                &values,
                false,
                6,
            )?);
            (
                "Mode shapes (SS solid, CC dashed); ω T0, ω̃ T0 and ζ̃ of the first six modes against Π1, soft foundation",
                panels,
            )
        }
        Figure::Fig5 => {
            let values = SweepSpec::range("pi9", ranges::PI9, 61, true)?;
            let variants = [
                Variant {
                    label: "soft",
                    scenario: base.clone(),
                },
                Variant {
                    label: "stiff",
                    scenario: paper_case_stiff()?,
                },
            ];
            let [_, omega, zeta] = modal_panels(&variants, "pi9", "Π9 = τ1/T0", &values, true, 6)?;
            (
                "ω̃ T0 and ζ̃ of the first six modes against Π9; soft (Π7 = 1.91e5) solid, stiff (Π7 = 1.30e6) dashed",
                vec![omega, zeta],
            )
        }
        Figure::Fig6 => {
            let (lo, hi) = ranges::MODES;
            let values: Vec<f64> = (lo..=hi).map(|m| m as f64).collect();
            (
                "Peaks against the number of modes m; exact solid, MSE dashed",
                peaks(
                    &|s, v| set_number(s, "analysis.modes", v),
                    values,
                    "m, modes retained (dimensionless)",
                    false,
                )?,
            )
        }
        Figure::Fig7 => (
            "Peaks against Π3 (oscillator mass); exact solid, MSE dashed",
            peaks(
                &|s, v| set_pi(s, 3, v),
                SweepSpec::range("pi3", ranges::PI3, 9, false)?,
                "Π3 = m_v/M0 (dimensionless)",
                false,
            )?,
        ),
        Figure::Fig8 => (
            "Peaks against Π4 (oscillator frequency); exact solid, MSE dashed",
            peaks(
                &|s, v| set_pi(s, 4, v),
                SweepSpec::range("pi4", ranges::PI4, 9, false)?,
                "Π4 = ω_v T0 (dimensionless)",
                false,
            )?,
        ),
        Figure::Fig9 => (
            "Peaks against Π7 (equilibrium modulus, Π8 = 0.35 Π7); exact solid, MSE dashed",
            peaks(
                &set_foundation,
                SweepSpec::range("pi7", ranges::PI7, 9, false)?,
                "Π7 = K0 L0 T0²/M0 (dimensionless)",
                false,
            )?,
        ),
        Figure::Fig10 => (
            "Peaks against Π9 (relaxation time); exact solid, MSE dashed",
            peaks(
                &|s, v| set_pi(s, 9, v),
                SweepSpec::range("pi9", ranges::PI9, 13, true)?,
                "Π9 = τ1/T0 (dimensionless)",
                true,
            )?,
        ),
    };
    Ok(Study {
        study: figure.name().to_string(),
        caption: caption.to_string(),
        panels,
    })
}
