//! The nine dimensionless groups of the paper (§5, Buckingham Π theorem with
//! ρ_bA_b, E_bJ_b and g as the dimensionally independent set; EQUATIONS.md §8).
//!
//! Scales: L0 = (E_bJ_b/(ρ_bA_b g))^{1/3}, T0 = (E_bJ_b/(ρ_bA_b g⁴))^{1/6},
//! M0 = ρ_bA_b L0.  Π1 = L_b/L0, Π2 = ζ_b, Π3 = m_v/M0, Π4 = ω_v T0, Π5 = ζ_v,
//! Π6 = T_tr/T0, Π7 = K0 L0 T0²/M0, Π8 = K1 L0 T0²/M0, Π9 = τ1/T0.

use serde::{Deserialize, Serialize};

use super::scenario::Scenario;
use crate::error::{Error, Result};

/// The length, time and mass scales built from ρ_bA_b, E_bJ_b and g.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Scales {
    /// L0 = (E_bJ_b/(ρ_bA_b g))^{1/3}, m.
    pub length: f64,
    /// T0 = (E_bJ_b/(ρ_bA_b g⁴))^{1/6}, s.
    pub time: f64,
    /// M0 = ρ_bA_b L0, kg.
    pub mass: f64,
    /// Stiffness-per-length scale M0/(L0 T0²), N/m² (Π7 = K0 / this).
    pub modulus: f64,
}

impl Scales {
    /// The scales of a scenario's beam and gravity.
    pub fn of(scenario: &Scenario) -> Scales {
        let rho_a = scenario.beam.mass_per_length();
        let ej = scenario.beam.flexural_stiffness();
        let g = scenario.analysis.gravity;
        let length = (ej / (rho_a * g)).cbrt();
        let time = (length / g).sqrt();
        let mass = rho_a * length;
        Scales {
            length,
            time,
            mass,
            modulus: mass / (length * time * time),
        }
    }
}

/// The nine groups Π1 … Π9.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PiGroups {
    /// L_b / L0 — span.
    pub pi1: f64,
    /// ζ_b — beam damping.
    pub pi2: f64,
    /// m_v / M0 — vehicle mass.
    pub pi3: f64,
    /// ω_v T0 — vehicle frequency.
    pub pi4: f64,
    /// ζ_v — vehicle damping.
    pub pi5: f64,
    /// T_tr / T0 — travel time.
    pub pi6: f64,
    /// K0 L0 T0² / M0 — equilibrium modulus.
    pub pi7: f64,
    /// K1 L0 T0² / M0 — first Maxwell branch's stiffness (0 when there is none).
    pub pi8: f64,
    /// τ1 / T0 — first Maxwell branch's relaxation time (0 when there is none).
    pub pi9: f64,
}

/// The keys `pi1` … `pi9`, with what each one sets.
pub const PI_KEYS: [(&str, &str); 9] = [
    (
        "pi1",
        "span L_b/L0 (sets beam.length, keeps the travel time)",
    ),
    ("pi2", "beam damping ratio (sets beam.damping_ratio)"),
    ("pi3", "vehicle mass m_v/M0 (sets oscillator.mass)"),
    (
        "pi4",
        "vehicle frequency ω_v T0 (sets oscillator.frequency)",
    ),
    (
        "pi5",
        "vehicle damping ratio (sets oscillator.damping_ratio)",
    ),
    ("pi6", "travel time T_tr/T0 (sets transit.speed)"),
    (
        "pi7",
        "equilibrium modulus K0 L0 T0²/M0 (sets foundation.equilibrium_modulus)",
    ),
    (
        "pi8",
        "first branch stiffness K1 L0 T0²/M0 (sets foundation.maxwell[0].stiffness)",
    ),
    (
        "pi9",
        "first branch relaxation time τ1/T0 (sets foundation.maxwell[0].relaxation_time)",
    ),
];

impl PiGroups {
    /// The groups of a scenario (its lead vehicle and first Maxwell branch).
    pub fn of(scenario: &Scenario) -> PiGroups {
        let s = Scales::of(scenario);
        let first = scenario.foundation.maxwell.first();
        PiGroups {
            pi1: scenario.beam.length / s.length,
            pi2: scenario.beam.damping_ratio,
            pi3: scenario.oscillator.mass / s.mass,
            pi4: scenario.oscillator.frequency * s.time,
            pi5: scenario.oscillator.damping_ratio,
            pi6: scenario.travel_time() / s.time,
            pi7: scenario.foundation.equilibrium_modulus / s.modulus,
            pi8: first.map_or(0.0, |b| b.stiffness / s.modulus),
            pi9: first.map_or(0.0, |b| b.relaxation_time / s.time),
        }
    }

    /// The value of group `k` (1 … 9).
    pub fn get(&self, k: usize) -> f64 {
        [
            self.pi1, self.pi2, self.pi3, self.pi4, self.pi5, self.pi6, self.pi7, self.pi8,
            self.pi9,
        ][k - 1]
    }
}

/// Which group a key names: `pi3` → 3.
pub fn pi_index(key: &str) -> Option<usize> {
    let k: usize = key.strip_prefix("pi")?.parse().ok()?;
    (1..=9).contains(&k).then_some(k)
}

/// Set group `k` to `value`, changing the matching dimensional value with
/// ρ_bA_b, E_bJ_b and g held fixed and every other group unchanged.
/// (Π1 moves the span and the speed with it, so the travel time Π6 stays.)
pub fn set_pi(scenario: &mut Scenario, k: usize, value: f64) -> Result<()> {
    let key = format!("pi{k}");
    if !value.is_finite() {
        return Err(Error::invalid(key, value, "a finite number"));
    }
    let s = Scales::of(scenario);
    let positive = |v: f64| {
        if v > 0.0 {
            Ok(v)
        } else {
            Err(Error::invalid(format!("pi{k}"), v, "a number > 0"))
        }
    };
    let non_negative = |v: f64| {
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(Error::invalid(format!("pi{k}"), v, "a number ≥ 0"))
        }
    };
    match k {
        1 => {
            let travel_time = scenario.travel_time();
            scenario.beam.length = positive(value)? * s.length;
            scenario.transit.speed = scenario.beam.length / travel_time;
        }
        2 => {
            if !(0.0..1.0).contains(&value) {
                return Err(Error::invalid(key, value, "a damping ratio in [0, 1)"));
            }
            scenario.beam.damping_ratio = value
        }
        3 => scenario.oscillator.mass = positive(value)? * s.mass,
        4 => scenario.oscillator.frequency = positive(value)? / s.time,
        5 => {
            if !(0.0..=10.0).contains(&value) {
                return Err(Error::invalid(key, value, "a damping ratio in [0, 10]"));
            }
            scenario.oscillator.damping_ratio = value
        }
        6 => {
            let speed = scenario.beam.length / (positive(value)? * s.time);
            if speed > super::validate::MAX_SPEED {
                return Err(Error::invalid(
                    key,
                    value,
                    format!(
                        "a travel time T_tr/T0 ≥ {:e} (a speed up to {:e} m/s on this span)",
                        scenario.beam.length / (super::validate::MAX_SPEED * s.time),
                        super::validate::MAX_SPEED
                    ),
                ));
            }
            scenario.transit.speed = speed
        }
        7 => scenario.foundation.equilibrium_modulus = non_negative(value)? * s.modulus,
        8 | 9 => {
            let v = positive(value)?;
            let branch = scenario.foundation.maxwell.first_mut().ok_or_else(|| {
                Error::invalid(
                    key.clone(),
                    value,
                    "a foundation with a Maxwell branch (this one is purely elastic)",
                )
            })?;
            if k == 8 {
                branch.stiffness = v * s.modulus;
            } else {
                branch.relaxation_time = v * s.time;
            }
        }
        _ => {
            return Err(Error::invalid(key, value, "pi1 … pi9"));
        }
    }
    Ok(())
}
