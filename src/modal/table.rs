//! The table of modes shown by `railvib modes` and the TUI: exact and MSE
//! frequencies, SI and dimensionless (× T0), and MSE damping ratios.

use serde::{Deserialize, Serialize};

use super::basis::ModalBasis;
use super::mse::mse_mode;
use crate::model::{Scales, Scenario};

/// One row of the mode table (field names are the `modes` JSON contract).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeRow {
    /// 1-based mode number.
    pub index: usize,
    /// γ_i = β_i L.
    pub gamma: f64,
    /// α_i, 1/s².
    pub alpha: f64,
    /// ω_i, rad/s.
    pub omega: f64,
    /// ω_i T0.
    pub omega_dimensionless: f64,
    /// MSE ω̃_i, rad/s.
    pub mse_omega: f64,
    /// ω̃_i T0.
    pub mse_omega_dimensionless: f64,
    /// MSE ζ̃_i.
    pub mse_damping_ratio: f64,
}

/// The table for a basis of the scenario's beam and foundation.
pub fn mode_table(scenario: &Scenario, basis: &ModalBasis) -> Vec<ModeRow> {
    let t0 = Scales::of(scenario).time;
    basis
        .modes
        .iter()
        .map(|m| {
            let mse = mse_mode(
                m.alpha,
                &scenario.foundation,
                basis.mass_per_length,
                scenario.beam.damping_ratio,
            );
            ModeRow {
                index: m.index,
                gamma: m.gamma,
                alpha: m.alpha,
                omega: m.omega,
                omega_dimensionless: m.omega * t0,
                mse_omega: mse.omega,
                mse_omega_dimensionless: mse.omega * t0,
                mse_damping_ratio: mse.damping_ratio,
            }
        })
        .collect()
}
