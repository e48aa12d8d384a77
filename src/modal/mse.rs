//! The Modal Strain Energy (MSE) approximation (paper Appendix I, Eqs. A.31–A.32):
//! each mode becomes a Kelvin-Voigt oscillator with
//! ω̃_i = sqrt(α_i + Re K(ω̃_i)/ρ_bA_b) and ζ̃_i = ζ_b + Im K(ω̃_i)/(2 ω̃_i² ρ_bA_b).

use crate::model::Foundation;

/// The MSE equivalent of one mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MseMode {
    /// ω̃_i, rad/s.
    pub omega: f64,
    /// ζ̃_i.
    pub damping_ratio: f64,
}

/// ω̃ and ζ̃ for a mode of eigenvalue `alpha` (1/s²).
///
/// Re K rises monotonically from K0 to K(∞) = K0 + Σ K_k, so the root of
/// ω − sqrt(α + Re K(ω)/ρA) lies between sqrt(α + K0/ρA) and
/// sqrt(α + K(∞)/ρA); it is found by bisection to machine precision.
pub fn mse_mode(
    alpha: f64,
    foundation: &Foundation,
    mass_per_length: f64,
    beam_damping: f64,
) -> MseMode {
    let g = |w: f64| (alpha + foundation.storage_modulus(w) / mass_per_length).sqrt();
    let mut lo = (alpha + foundation.equilibrium_modulus / mass_per_length).sqrt();
    let mut hi = (alpha + foundation.instantaneous_modulus() / mass_per_length).sqrt();
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if mid - g(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let omega = 0.5 * (lo + hi);
    let damping_ratio = if omega > 0.0 {
        beam_damping + foundation.loss_modulus(omega) / (2.0 * omega * omega * mass_per_length)
    } else {
        beam_damping
    };
    MseMode {
        omega,
        damping_ratio,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::MaxwellBranch;

    #[test]
    fn elastic_foundation_gives_the_exact_frequency_and_no_damping() {
        let f = Foundation {
            equilibrium_modulus: 4.0,
            maxwell: vec![],
        };
        let m = mse_mode(5.0, &f, 1.0, 0.01);
        assert!((m.omega - 3.0).abs() < 1e-14);
        assert_eq!(m.damping_ratio, 0.01);
    }

    #[test]
    fn root_satisfies_its_equation() {
        let f = Foundation {
            equilibrium_modulus: 5.2e6,
            maxwell: vec![MaxwellBranch {
                stiffness: 1.8e6,
                relaxation_time: 0.005,
            }],
        };
        let (alpha, rho_a) = (4.0e4, 60.0);
        let m = mse_mode(alpha, &f, rho_a, 0.0);
        let residual = m.omega - (alpha + f.storage_modulus(m.omega) / rho_a).sqrt();
        assert!(residual.abs() < 1e-10 * m.omega);
        assert!(m.omega > (alpha + 5.2e6 / rho_a).sqrt());
    }
}
