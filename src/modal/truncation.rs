//! The modal truncation error of the displacement under a load, estimated
//! from the modes left out (docs/THEORY.md §6.4).
//!
//! A load F at x deflects the beam statically by u(x) = F Σ_i φ_i(x)²/ω_i².
//! The modes beyond the basis have frequencies far above what the moving
//! loads force, so they respond quasi-statically: what truncation at m
//! misses is their share of the static compliance,
//!   e_m(x) = Σ_{i>m} φ_i(x)²/ω_i² / Σ_i φ_i(x)²/ω_i²,
//! with φ_i(x)² of the left-out modes at its mean over the span, 1/(ρ_bA_b L)
//! (their shapes oscillate too fast to say more), and their roots from the
//! asymptotic forms γ_i ≈ (i + c)π of docs/THEORY.md §3. The tail falls as
//! m⁻³ once α_i dominates K0/ρ_bA_b.

use super::basis::ModalBasis;
use crate::model::{Boundary, FoundationLaw, Scenario};

/// γ of mode `index` (1-based) for modes past the basis: exact for simply
/// supported beams, the asymptotic root otherwise (exact to e^{−γ}).
fn asymptotic_gamma(boundary: Boundary, index: usize) -> f64 {
    use std::f64::consts::PI;
    let i = index as f64;
    match boundary {
        Boundary::SimplySupported => i * PI,
        Boundary::ClampedClamped => (i + 0.5) * PI,
        Boundary::FreeFree => (i - 2.0 + 0.5) * PI,
        Boundary::ClampedFree => (i - 0.5) * PI,
        Boundary::ClampedPinned => (i + 0.25) * PI,
    }
}

/// Σ_{i>m} φ_i²/ω_i² of the modes left out, with φ_i² at its span mean.
fn tail_sum(scenario: &Scenario, basis: &ModalBasis, modes: usize) -> f64 {
    let rho_a = basis.mass_per_length;
    let l = basis.length;
    let stiffness = scenario.beam.flexural_stiffness() / rho_a;
    let shift = scenario.foundation.equilibrium_modulus() / rho_a;
    let mean_phi2 = 1.0 / (rho_a * l);
    let w2 = |i: usize| stiffness * (asymptotic_gamma(basis.boundary, i) / l).powi(4) + shift;
    let last = modes + 400;
    let sum: f64 = (modes + 1..=last).map(|i| mean_phi2 / w2(i)).sum();
    // Beyond, α_i ≫ K0/ρA and γ_i ≈ iπ: Σ_{i>N} 1/(a i⁴) ≈ 1/(3 a (N + ½)³).
    let a = stiffness * (std::f64::consts::PI / l).powi(4);
    sum + mean_phi2 / (3.0 * a * (last as f64 + 0.5).powi(3))
}

/// The share of the static compliance that the modes beyond the first
/// `modes` of a basis carry, at any place of the span.
#[derive(Debug, Clone)]
pub struct StaticTail<'a> {
    basis: &'a ModalBasis,
    modes: usize,
    tail: f64,
}

impl<'a> StaticTail<'a> {
    /// The tail of `basis` truncated at `modes` (at most its length).
    pub fn new(scenario: &Scenario, basis: &'a ModalBasis, modes: usize) -> StaticTail<'a> {
        let modes = modes.min(basis.len());
        StaticTail {
            basis,
            modes,
            tail: tail_sum(scenario, basis, modes),
        }
    }

    /// Its share at `x` (0 … 1).
    pub fn at(&self, x: f64) -> f64 {
        let head: f64 = self
            .basis
            .modes
            .iter()
            .take(self.modes)
            .filter(|m| m.omega > 0.0)
            .map(|m| m.shape.eval(x).phi.powi(2) / (m.omega * m.omega))
            .sum();
        if head + self.tail > 0.0 {
            self.tail / (head + self.tail)
        } else {
            0.0
        }
    }
}

/// The share of the static compliance at `x` that the modes beyond the first
/// `modes` of `basis` carry (0 … 1).
pub fn static_tail(scenario: &Scenario, basis: &ModalBasis, modes: usize, x: f64) -> f64 {
    StaticTail::new(scenario, basis, modes).at(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::preset::load_preset;

    #[test]
    fn the_tail_at_midspan_of_a_simply_supported_beam_on_a_bed_is_the_odd_modes_sum() {
        // SS: φ_i(L/2)² = 2/(ρAL) for odd i, 0 for even; ω_i² = (K0/ρA)(1 + (i/i*)⁴).
        // Independently: e_m = Σ_{i>m} ½w_i / (Σ_{odd i ≤ m} w_i + Σ_{i>m} ½w_i).
        let s = load_preset("uic60-soft").unwrap();
        let basis = ModalBasis::of(&s);
        let rho_a = s.beam.mass_per_length();
        let k0 = s.foundation.equilibrium_modulus();
        let alpha1 =
            s.beam.flexural_stiffness() / rho_a * (std::f64::consts::PI / s.beam.length).powi(4);
        let w = |i: usize| 1.0 / (alpha1 * (i as f64).powi(4) + k0 / rho_a);
        let head: f64 = (1..=12).filter(|i| i % 2 == 1).map(w).sum();
        let tail: f64 = (13..200_000).map(|i| 0.5 * w(i)).sum();
        let expected = tail / (head + tail);
        let got = static_tail(&s, &basis, 12, 0.5 * s.beam.length);
        assert!((got / expected - 1.0).abs() < 1e-4, "{got} vs {expected}");
        // About 5 % at the paper's 12 modes, falling as m⁻³.
        assert!((0.03..0.07).contains(&got), "{got}");
        let at_24 = static_tail(
            &s,
            &ModalBasis::new(&s, s.beam.boundary, 24),
            24,
            0.5 * s.beam.length,
        );
        assert!(at_24 < got / 5.0, "{at_24}");
    }
}
