//! The wheel–rail contact law of a vehicle's wheels (docs/THEORY.md §4.3):
//! - `linear`: a spring k_H, F = k_H δ, which may pull (F < 0 is reported as
//!   a wheel that would lift);
//! - `hertz`: F = C_H δ^{3/2} for δ > 0 and F = 0 for δ ≤ 0 (the wheel is in
//!   the air), δ = w − u − r the compression (Hertz, *Über die Berührung
//!   fester elastischer Körper*, 1882; Johnson, *Contact Mechanics*, §4.2).
//!
//! Linearised about a static load W, the Hertz law's tangent stiffness is
//! k_H = dF/dδ = (3/2) C_H^{2/3} W^{1/3}; its secant W/δ_0 = C_H^{2/3} W^{1/3}.

use serde::{Deserialize, Serialize};

use crate::model::named::named_options;

/// How a wheel presses on the rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactLaw {
    /// A linear spring `contact_stiffness` that never lets go.
    #[default]
    Linear,
    /// The Hertz law with `hertz_constant`, lifting off where δ ≤ 0.
    Hertz,
}

named_options!(ContactLaw { Linear => "linear", Hertz => "hertz" });

impl ContactLaw {
    /// True for the linear law (what the TOML leaves out).
    pub fn is_linear(&self) -> bool {
        *self == ContactLaw::Linear
    }
}

/// F = C_H max(δ, 0)^{3/2}, N, and dF/dδ, N/m.
pub fn hertz_force(constant: f64, compression: f64) -> (f64, f64) {
    if compression > 0.0 {
        let root = compression.sqrt();
        (constant * compression * root, 1.5 * constant * root)
    } else {
        (0.0, 0.0)
    }
}

/// C_H^{2/3} W^{1/3}: the secant stiffness W/δ_0 at the static load W, N/m.
pub fn hertz_secant_stiffness(constant: f64, load: f64) -> f64 {
    constant.powf(2.0 / 3.0) * load.max(0.0).cbrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The secant is W over the static compression (W/C_H)^{2/3}, the tangent
    /// 3/2 of it, and the force's derivative matches a central difference.
    #[test]
    fn the_hertz_law_and_its_stiffnesses() {
        let (c, w): (f64, f64) = (1.0e11, 60.0e3);
        let d0 = (w / c).powf(2.0 / 3.0);
        let (f, k) = hertz_force(c, d0);
        assert!((f - w).abs() < 1e-9 * w);
        assert!((hertz_secant_stiffness(c, w) - w / d0).abs() < 1e-9 * w / d0);
        assert!((k - 1.5 * w / d0).abs() < 1e-9 * k);
        let e = 1e-6 * d0;
        let fd = (hertz_force(c, d0 + e).0 - hertz_force(c, d0 - e).0) / (2.0 * e);
        assert!((fd - k).abs() < 1e-6 * k);
        assert_eq!(hertz_force(c, -1e-3), (0.0, 0.0));
    }
}
