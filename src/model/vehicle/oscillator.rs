//! The paper's moving oscillator (Muscolino & Palmeri, §3; docs/THEORY.md §4):
//! a mass m on a spring k = m ω² and dashpot c = 2 ζ ω m riding on the rail,
//! m ẅ + c (ẇ − u̇ − ṙ) + k (w − u − r) = m g (r the irregularity),
//! optionally with an unsprung wheel under the spring (`wheel.rs`).

use super::dynamics::{Contact, Coupling, Dof, VehicleDynamics, VehicleModel, check_stands};
use super::wheel::Wheels;

/// A single-degree-of-freedom spring-mass-dashpot vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillator {
    /// m_v, kg.
    pub mass: f64,
    /// ω_v = sqrt(k_v/m_v), rad/s.
    pub frequency: f64,
    /// ζ_v = c_v/(2 ω_v m_v).
    pub damping_ratio: f64,
    /// The unsprung wheel under the spring (mass 0: none).
    pub wheels: Wheels,
}

impl Oscillator {
    /// k_v = m_v ω_v², N/m.
    pub fn stiffness(&self) -> f64 {
        self.mass * self.frequency * self.frequency
    }
    /// c_v = 2 ζ_v ω_v m_v, N s/m.
    pub fn damping(&self) -> f64 {
        2.0 * self.damping_ratio * self.frequency * self.mass
    }
}

impl VehicleModel for Oscillator {
    fn dynamics(&self, gravity: f64) -> VehicleDynamics {
        self.wheels.under(
            VehicleDynamics {
                dofs: vec![Dof {
                    name: "bounce",
                    mass: self.mass,
                    translates: true,
                }],
                stiffness: vec![0.0],
                damping: vec![0.0],
                contacts: vec![Contact {
                    offset: 0.0,
                    coupling: Coupling::Spring {
                        attach: vec![1.0],
                        stiffness: self.stiffness(),
                        damping: self.damping(),
                        hertz: None,
                        rigid_wheel: None,
                    },
                }],
                body: Some(0),
            },
            gravity,
        )
    }

    fn highest_frequency(&self, gravity: f64) -> f64 {
        if self.wheels.present() {
            self.dynamics(gravity)
                .rigid_ground_frequencies()
                .and_then(|w| w.last().copied())
                .unwrap_or(0.0)
        } else {
            self.frequency
        }
    }

    fn check(&self, gravity: f64) -> Option<(&'static str, String)> {
        let weight = self.mass * gravity;
        if !(weight.is_finite() && weight > 0.0) {
            return Some(("mass", format!("the weight m_v g = {weight:e} N")));
        }
        let k = self.stiffness();
        let sag = gravity / (self.frequency * self.frequency);
        if !(k.is_finite() && k > 0.0 && self.damping().is_finite() && sag.is_finite()) {
            return Some((
                "frequency",
                format!("k_v = {k:e} N/m, static spring compression g/ω_v² = {sag:e} m"),
            ));
        }
        if self.wheels.present() {
            return check_stands(
                self,
                gravity,
                ("wheel_mass", self.wheels.mass),
                "contact_stiffness",
            );
        }
        None
    }
}
