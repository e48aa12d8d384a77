//! A rail profile drawn from a published spectrum (docs/THEORY.md §4.1).
//!
//! The German track spectra (ORE/ERRI B176; as tabulated e.g. in W. Zhai,
//! *Vehicle–Track Coupled Dynamics*, Springer, 2020) give the vertical
//! profile's one-sided power spectral density in the spatial frequency Ω
//! (rad/m):
//!   S(Ω) = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²)),  Ω_c = 0.8246 rad/m, Ω_r = 0.0206 rad/m,
//! A_v = 4.032e-7 m rad (low disturbance) or 1.080e-6 m rad (high), S in m²/(rad/m).
//! The profile is the sum of N harmonics equally spaced over the band
//! Ω ∈ [2π/λ_max, 2π/λ_min] (ΔΩ apart, each at the middle of its slice),
//!   r(x) = Σ_k sqrt(2 S(Ω_k) ΔΩ) cos(Ω_k x + φ_k),
//! whose variance is Σ S(Ω_k) ΔΩ ≈ ∫ S dΩ over the band; the phases φ_k are
//! uniform on [0, 2π) from SplitMix64 (Steele, Lea & Flood, OOPSLA 2014) of
//! the seed, and cos is the `libm` crate's (a port of musl's), so the same
//! seed gives the same profile bit for bit on every machine.

use serde::{Deserialize, Serialize};

use crate::model::named::named_options;

/// Harmonics summed.
pub const HARMONICS: usize = 1000;

/// The spectra railvib knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Spectrum {
    /// German low disturbance (high-speed lines).
    #[default]
    GermanLow,
    /// German high disturbance.
    GermanHigh,
}

named_options!(Spectrum { GermanLow => "german-low", GermanHigh => "german-high" });

impl Spectrum {
    /// S(Ω), m²/(rad/m), Ω in rad/m.
    pub fn density(self, omega: f64) -> f64 {
        const OMEGA_C: f64 = 0.8246;
        const OMEGA_R: f64 = 0.0206;
        let a_v = match self {
            Spectrum::GermanLow => 4.032e-7,
            Spectrum::GermanHigh => 1.080e-6,
        };
        let w2 = omega * omega;
        a_v * OMEGA_C * OMEGA_C / ((w2 + OMEGA_R * OMEGA_R) * (w2 + OMEGA_C * OMEGA_C))
    }
}

/// SplitMix64: the next state and its output.
pub fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// What a drawn profile is drawn from: a spectrum over a band of
/// wavelengths, and the seed of its phases.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// The spectrum.
    pub spectrum: Spectrum,
    /// The seed of the random phases.
    pub seed: u64,
    /// λ_min, m.
    pub min_wavelength: f64,
    /// λ_max, m.
    pub max_wavelength: f64,
}

/// The harmonics (Ω_k, amplitude, phase) of a spectrum's profile.
pub fn harmonics(irr: &Band) -> Vec<(f64, f64, f64)> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let (lo, hi) = (two_pi / irr.max_wavelength, two_pi / irr.min_wavelength);
    let d = (hi - lo) / HARMONICS as f64;
    let mut state = irr.seed;
    (0..HARMONICS)
        .map(|k| {
            let omega = lo + (k as f64 + 0.5) * d;
            let amplitude = (2.0 * irr.spectrum.density(omega) * d).sqrt();
            // 53 random bits → [0, 1).
            let u = (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
            (omega, amplitude, two_pi * u)
        })
        .collect()
}

/// Samples (x, r) every λ_min/20 over `stretch` (and one λ_min beyond each end).
pub fn draw(irr: &Band, (from, to): (f64, f64)) -> (Vec<f64>, Vec<f64>) {
    let waves = harmonics(irr);
    let h = irr.min_wavelength / 20.0;
    let start = from - irr.min_wavelength;
    let n = (((to - from) + 2.0 * irr.min_wavelength) / h).ceil() as usize + 1;
    let x: Vec<f64> = (0..n).map(|j| start + j as f64 * h).collect();
    let r = x
        .iter()
        .map(|&x| {
            waves
                .iter()
                .map(|&(w, a, p)| a * libm::cos(w * x + p))
                .sum()
        })
        .collect();
    (x, r)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SplitMix64's reference outputs for seed 1234567 (the test vector of
    /// Vigna's splitmix64.c).
    #[test]
    fn splitmix64_matches_its_reference_outputs() {
        let mut s = 1_234_567u64;
        let got: Vec<u64> = (0..3).map(|_| splitmix64(&mut s)).collect();
        assert_eq!(
            got,
            [
                6457827717110365317,
                3203168211198807973,
                9817491932198370423
            ]
        );
    }

    fn band(seed: u64) -> Band {
        Band {
            spectrum: Spectrum::GermanHigh,
            seed,
            min_wavelength: 1.0,
            max_wavelength: 30.0,
        }
    }

    /// Over 3 km the drawn profile's mean square is the spectrum's integral
    /// over the band (Simpson's rule on 20 000 panels here, not the code's
    /// harmonics) within 5 %; the same seed draws the same profile, another
    /// seed another one.
    #[test]
    fn a_drawn_profile_has_the_spectrum_variance_and_is_reproducible() {
        let irr = band(42);
        let (x, r) = draw(&irr, (0.0, 3000.0));
        let mean_square = r.iter().map(|v| v * v).sum::<f64>() / r.len() as f64;
        let (lo, hi) = (
            2.0 * std::f64::consts::PI / 30.0,
            2.0 * std::f64::consts::PI,
        );
        let n = 20_000;
        let h = (hi - lo) / n as f64;
        let integral: f64 = (0..=n)
            .map(|k| {
                let w = if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * Spectrum::GermanHigh.density(lo + k as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0;
        assert!(
            (mean_square / integral - 1.0).abs() < 0.05,
            "{mean_square} vs {integral}"
        );
        assert_eq!(draw(&irr, (0.0, 3000.0)), (x, r.clone()));
        assert_ne!(draw(&band(43), (0.0, 3000.0)).1, r);
    }
}
