//! A two-axle bogie (docs/THEORY.md §4): a frame of mass M and pitch inertia
//! J in bounce z and pitch θ on two primary suspensions (k, c per axle) at
//! ± a/2 from its centre, optionally each over an unsprung wheel
//! (`wheel.rs`). The suspension points are y_front = z + (a/2) θ and
//! y_rear = z − (a/2) θ (θ > 0 pitches the front down), so
//!   M z̈ = M g − F_front − F_rear,   J θ̈ = −(a/2) (F_front − F_rear),
//! F = k (y − u − r) + c (ẏ − u̇ − ṙ) at each axle without wheels.

use super::dynamics::{Contact, Coupling, Dof, VehicleDynamics, VehicleModel, check_stands};
use super::wheel::Wheels;

/// A two-axle bogie.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bogie {
    /// M, kg: the frame.
    pub mass: f64,
    /// J, kg m²: the frame's pitch inertia.
    pub pitch_inertia: f64,
    /// a, m: between the two axles.
    pub axle_spacing: f64,
    /// k, N/m: primary suspension per axle.
    pub stiffness: f64,
    /// c, N s/m: primary damping per axle.
    pub damping: f64,
    /// The unsprung wheel under each axle's suspension (mass 0: none).
    pub wheels: Wheels,
}

/// A rigid body's two DOFs in the vertical plane: bounce (its `mass`) and
/// pitch (its `pitch_inertia`).
pub(super) fn bounce_and_pitch(mass: f64, pitch_inertia: f64) -> [Dof; 2] {
    let dof = |name, mass, translates| Dof {
        name,
        mass,
        translates,
    };
    [
        dof("bounce", mass, true),
        dof("pitch", pitch_inertia, false),
    ]
}

impl Bogie {
    /// The frame's two DOFs (bounce, pitch).
    pub(super) fn dofs(&self) -> [Dof; 2] {
        bounce_and_pitch(self.mass, self.pitch_inertia)
    }

    /// The two axles' contacts for a frame whose (bounce, pitch) are DOFs
    /// `at`, `at + 1` of `n`, the front axle `offset` behind the vehicle's front.
    pub(super) fn axles(&self, n: usize, at: usize, offset: f64) -> [Contact; 2] {
        let half = 0.5 * self.axle_spacing;
        let axle = |sign: f64, behind: f64| {
            let mut attach = vec![0.0; n];
            attach[at] = 1.0;
            attach[at + 1] = sign * half;
            Contact {
                offset: offset + behind,
                coupling: Coupling::Spring {
                    attach,
                    stiffness: self.stiffness,
                    damping: self.damping,
                    hertz: None,
                    rigid_wheel: None,
                },
            }
        };
        [axle(1.0, 0.0), axle(-1.0, self.axle_spacing)]
    }
}

impl VehicleModel for Bogie {
    fn dynamics(&self, gravity: f64) -> VehicleDynamics {
        self.wheels.under(
            VehicleDynamics {
                dofs: self.dofs().to_vec(),
                stiffness: vec![0.0; 4],
                damping: vec![0.0; 4],
                contacts: self.axles(2, 0, 0.0).to_vec(),
                body: Some(0),
            },
            gravity,
        )
    }

    fn check(&self, gravity: f64) -> Option<(&'static str, String)> {
        check_stands(self, gravity, ("mass", self.mass), "axle_spacing")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bounce sqrt(2k/M) and pitch sqrt(k a²/(2J)): the two rigid-ground
    /// frequencies of a symmetric bogie, uncoupled (docs/THEORY.md §4).
    #[test]
    fn bounce_and_pitch_frequencies_are_the_textbook_ones() {
        let b = Bogie {
            mass: 2600.0,
            pitch_inertia: 1500.0,
            axle_spacing: 2.5,
            stiffness: 1.2e6,
            damping: 0.0,
            wheels: Wheels::default(),
        };
        let w = b.dynamics(9.81).rigid_ground_frequencies().unwrap();
        let bounce = (2.0 * 1.2e6 / 2600.0f64).sqrt();
        let pitch = (1.2e6 * 2.5 * 2.5 / (2.0 * 1500.0f64)).sqrt();
        let mut expected = [bounce, pitch];
        expected.sort_by(f64::total_cmp);
        for (a, b) in w.iter().zip(expected) {
            assert!((a - b).abs() < 1e-9 * b, "{w:?} vs {expected:?}");
        }
        // Each axle carries half the frame's weight.
        let loads = b.dynamics(9.81).static_loads(9.81);
        for f in loads {
            assert!((f - 0.5 * 2600.0 * 9.81).abs() < 1e-6, "{f}");
        }
    }
}
