//! The foundation's frequency-dependent stiffness.
//!
//! Generalised Maxwell model (EQUATIONS.md §2, paper Eq. 13):
//! K(ω) = K0 + Σ_k K_k τ_k ω / (τ_k ω − j), with the e^{jωt} convention, so
//! Re K = K0 + Σ K_k (τω)²/(1+(τω)²) and Im K = Σ K_k τω/(1+(τω)²).

use super::scenario::Foundation;

impl Foundation {
    /// Storage modulus Re K(ω), N/m².
    pub fn storage_modulus(&self, omega: f64) -> f64 {
        self.equilibrium_modulus
            + self
                .maxwell
                .iter()
                .map(|b| {
                    let x = b.relaxation_time * omega;
                    b.stiffness * x * x / (1.0 + x * x)
                })
                .sum::<f64>()
    }

    /// Loss modulus Im K(ω), N/m².
    pub fn loss_modulus(&self, omega: f64) -> f64 {
        self.maxwell
            .iter()
            .map(|b| {
                let x = b.relaxation_time * omega;
                b.stiffness * x / (1.0 + x * x)
            })
            .sum()
    }

    /// Loss factor η(ω) = Im K / Re K.
    pub fn loss_factor(&self, omega: f64) -> f64 {
        self.loss_modulus(omega) / self.storage_modulus(omega)
    }

    /// Instantaneous (high-frequency) modulus K(∞) = K0 + Σ K_k, N/m².
    pub fn instantaneous_modulus(&self) -> f64 {
        self.equilibrium_modulus + self.maxwell.iter().map(|b| b.stiffness).sum::<f64>()
    }
}

#[cfg(test)]
mod tests {
    use super::super::scenario::{Foundation, MaxwellBranch};

    fn sls() -> Foundation {
        Foundation {
            equilibrium_modulus: 2.0e7,
            maxwell: vec![MaxwellBranch {
                stiffness: 0.7e7,
                relaxation_time: 0.01,
            }],
        }
    }

    #[test]
    fn limits_are_equilibrium_and_instantaneous_moduli() {
        let f = sls();
        assert_eq!(f.storage_modulus(0.0), 2.0e7);
        assert!((f.storage_modulus(1e9) - 2.7e7).abs() < 1.0);
        assert!(f.loss_modulus(1e9) < 1.0);
    }

    #[test]
    fn loss_factor_at_the_relaxation_frequency() {
        // At τω = 1: Re K = K0 + K1/2, Im K = K1/2, η = K1 / (2 K0 + K1).
        let f = sls();
        assert!((f.loss_factor(100.0) - 0.7 / (4.0 + 0.7)).abs() < 1e-15);
    }

    #[test]
    fn loss_peaks_at_inverse_relaxation_time_with_half_the_branch_stiffness() {
        // Im K1 τω/(1+τ²ω²) is largest at τω = 1, where it equals K1/2.
        let f = sls();
        let peak = f.loss_modulus(100.0);
        assert!((peak - 0.35e7).abs() < 1e-6);
        assert!(f.loss_modulus(90.0) < peak && f.loss_modulus(110.0) < peak);
    }
}
