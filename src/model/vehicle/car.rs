//! The vertical car model (docs/THEORY.md §4): a body of mass M_c and pitch
//! inertia J_c (bounce z_c, pitch θ_c) on two bogies whose centres are
//! ± l/2 from its centre (l = bogie spacing), through a secondary suspension
//! (k_s, c_s per bogie) between the body point above each bogie centre,
//! z_c ± (l/2) θ_c, and the bogie's bounce; each bogie as in `bogie.rs`
//! (frame in bounce and pitch, two axles on primary suspensions, optionally
//! an unsprung wheel under each, `wheel.rs`). Six DOFs plus the four wheels:
//! the usual ten-DOF vertical car. Its contacts, front first, are at
//! 0, a, l, l + a behind the front axle.

use super::bogie::Bogie;
use super::bogie::bounce_and_pitch;
use super::dynamics::{VehicleDynamics, VehicleModel, check_stands};

/// A car body on two identical bogies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Car {
    /// M_c, kg: the body.
    pub mass: f64,
    /// J_c, kg m²: the body's pitch inertia.
    pub pitch_inertia: f64,
    /// l, m: between the bogie centres.
    pub bogie_spacing: f64,
    /// k_s, N/m: secondary suspension per bogie.
    pub secondary_stiffness: f64,
    /// c_s, N s/m: secondary damping per bogie.
    pub secondary_damping: f64,
    /// Each bogie (its frame, axles, primary suspension and wheels).
    pub bogie: Bogie,
}

/// DOFs of a car.
const DOFS: usize = 6;

impl VehicleModel for Car {
    fn dynamics(&self, gravity: f64) -> VehicleDynamics {
        let [bounce, pitch] = self.bogie.dofs();
        let mut dofs = bounce_and_pitch(self.mass, self.pitch_inertia).to_vec();
        dofs.extend([bounce, pitch, bounce, pitch]);
        // Secondary: d_i = e_zc ± (l/2) e_θc − e_zi, K = k_s Σ d_i d_iᵀ.
        let half = 0.5 * self.bogie_spacing;
        let mut stiffness = vec![0.0; DOFS * DOFS];
        let mut damping = vec![0.0; DOFS * DOFS];
        for (sign, at) in [(1.0, 2), (-1.0, 4)] {
            let mut d = [0.0; DOFS];
            d[0] = 1.0;
            d[1] = sign * half;
            d[at] = -1.0;
            for r in 0..DOFS {
                for c in 0..DOFS {
                    stiffness[r * DOFS + c] += self.secondary_stiffness * d[r] * d[c];
                    damping[r * DOFS + c] += self.secondary_damping * d[r] * d[c];
                }
            }
        }
        let mut contacts = self.bogie.axles(DOFS, 2, 0.0).to_vec();
        contacts.extend(self.bogie.axles(DOFS, 4, self.bogie_spacing));
        self.bogie.wheels.under(
            VehicleDynamics {
                dofs,
                stiffness,
                damping,
                contacts,
                body: Some(0),
            },
            gravity,
        )
    }

    fn check(&self, gravity: f64) -> Option<(&'static str, String)> {
        // The bogie's own names, as the car's fields call them.
        if let Some((name, what)) = self.bogie.check(gravity) {
            let name = match name {
                "mass" => "bogie_mass",
                other => other,
            };
            return Some((name, what));
        }
        check_stands(self, gravity, ("mass", self.mass), "secondary_stiffness")
    }
}

#[cfg(test)]
mod tests {
    use super::super::Wheels;
    use super::*;

    fn car() -> Car {
        Car {
            mass: 16_000.0,
            pitch_inertia: 0.985e6,
            bogie_spacing: 19.0,
            secondary_stiffness: 430e3,
            secondary_damping: 20e3,
            bogie: Bogie {
                mass: 1307.5,
                pitch_inertia: 738.0,
                axle_spacing: 2.56,
                stiffness: 1.2e6,
                damping: 4e3,
                wheels: Wheels {
                    mass: 906.5,
                    contact_stiffness: 1.5e9,
                    ..Wheels::default()
                },
            },
        }
    }

    /// Statics by hand: each axle carries a quarter of the body, half a
    /// bogie frame and its wheel.
    #[test]
    fn each_axle_carries_its_share_of_the_weight() {
        let c = car();
        let g = 9.81;
        let share = (16_000.0 / 4.0 + 1307.5 / 2.0 + 906.5) * g;
        for f in c.dynamics(g).static_loads(g) {
            assert!((f - share).abs() < 1e-6 * share, "{f} vs {share}");
        }
        let offsets: Vec<f64> = c.dynamics(g).contacts.iter().map(|c| c.offset).collect();
        assert_eq!(offsets, [0.0, 2.56, 19.0, 21.56]);
    }

    /// With a stiff primary suspension the body's bounce tends to
    /// sqrt(2 k_s / M_c) and its pitch to sqrt(2 k_s (l/2)² / J_c).
    #[test]
    fn the_body_modes_tend_to_the_secondary_suspension_alone() {
        let mut c = car();
        c.bogie.stiffness = 1e12;
        let w = c.dynamics(9.81).rigid_ground_frequencies().unwrap();
        let bounce = (2.0 * 430e3 / 16_000.0f64).sqrt();
        let pitch = (2.0 * 430e3 * 9.5 * 9.5 / 0.985e6f64).sqrt();
        for f in [bounce, pitch] {
            assert!(
                w.iter().any(|v| (v - f).abs() < 1e-3 * f),
                "{f} not in {w:?}"
            );
        }
    }
}
