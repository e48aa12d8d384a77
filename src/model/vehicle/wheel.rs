//! Unsprung wheels (docs/THEORY.md §4): a wheel of mass m_w under each
//! suspension, one more DOF w, riding the rail on a contact spring. The
//! suspension (k, c) then acts between the vehicle point aᵀy and the wheel,
//! and the contact force on the rail is F(δ), δ = w − u − r, so
//!   m_w ẅ = m_w g + k (aᵀy − w) + c (aᵀẏ − ẇ) − F.
//! With the linear law F = k_H δ (F < 0 is a wheel that would lift; the
//! spring holds it); with the Hertz law F = C_H max(δ, 0)^{3/2} and the wheel
//! flies where δ ≤ 0 (`contact.rs`).

use super::contact::{ContactLaw, hertz_secant_stiffness};
use super::dynamics::{Contact, Coupling, Dof, VehicleDynamics};

/// The name of a wheel's DOF.
pub const WHEEL: &str = "wheel";

/// The wheels under every suspension of a vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Wheels {
    /// m_w, kg per wheel (0: no wheels, the suspension rides the rail).
    pub mass: f64,
    /// k_H, N/m: the linear law's contact stiffness.
    pub contact_stiffness: f64,
    /// The contact law.
    pub law: ContactLaw,
    /// C_H, N/m^{3/2}: the Hertz law's constant.
    pub hertz_constant: f64,
}

impl Wheels {
    /// True when there are wheels to add.
    pub fn present(&self) -> bool {
        self.mass > 0.0
    }

    /// True when the wheels ride the rail rigidly: the linear law with no
    /// contact stiffness (omitted or 0).
    pub fn rides_rigidly(&self) -> bool {
        self.present() && self.law.is_linear() && self.contact_stiffness == 0.0
    }

    /// `d` with a rigid wheel under each spring contact: no DOF of its own
    /// (w = u + r), its mass marked on the contact, which the steppers add to
    /// the rail's inertia there.
    fn riding(&self, mut d: VehicleDynamics) -> VehicleDynamics {
        for c in &mut d.contacts {
            if let Coupling::Spring { rigid_wheel, .. } = &mut c.coupling {
                *rigid_wheel = Some(self.mass);
            }
        }
        d
    }

    /// `d` with a wheel DOF under each spring contact: the spring's
    /// K += k (a − e_w)(a − e_w)ᵀ, C += c (a − e_w)(a − e_w)ᵀ, and the
    /// contact becomes the contact spring on e_w (for the Hertz law, its
    /// secant stiffness C_H^{2/3} W^{1/3} at the wheel's static load W under
    /// `gravity`, so the rest state is the law's). Unchanged without wheels.
    pub fn under(&self, d: VehicleDynamics, gravity: f64) -> VehicleDynamics {
        if !self.present() {
            return d;
        }
        if self.rides_rigidly() {
            return self.riding(d);
        }
        let linear = self.with_contact(d, gravity);
        if self.law.is_linear() {
            return linear;
        }
        // The wheels' static loads do not depend on the contact stiffness for
        // a statically determinate vehicle; a few passes settle the others.
        let mut loads = linear.static_loads(gravity);
        let mut hertz = linear;
        for _ in 0..4 {
            for (c, w) in hertz.contacts.iter_mut().zip(&loads) {
                if let Coupling::Spring {
                    stiffness, hertz, ..
                } = &mut c.coupling
                    && hertz.is_some()
                {
                    *stiffness = hertz_secant_stiffness(self.hertz_constant, *w);
                }
            }
            let next = hertz.static_loads(gravity);
            let settled = next
                .iter()
                .zip(&loads)
                .all(|(a, b)| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()));
            loads = next;
            if settled {
                break;
            }
        }
        hertz
    }

    /// `d` with the wheels on their contact springs: k_H, or for the Hertz
    /// law (marked `hertz: Some(C_H)`) a first guess, its secant at the
    /// wheel's own weight.
    fn with_contact(&self, d: VehicleDynamics, gravity: f64) -> VehicleDynamics {
        let hertz_mark = (!self.law.is_linear()).then_some(self.hertz_constant);
        let contact_stiffness = if self.law.is_linear() {
            self.contact_stiffness
        } else {
            hertz_secant_stiffness(self.hertz_constant, self.mass * gravity)
        };
        let springs = d
            .contacts
            .iter()
            .filter(|c| matches!(c.coupling, Coupling::Spring { .. }))
            .count();
        let n0 = d.len();
        let n = n0 + springs;
        let mut stiffness = vec![0.0; n * n];
        let mut damping = vec![0.0; n * n];
        for r in 0..n0 {
            for c in 0..n0 {
                stiffness[r * n + c] = d.stiffness[r * n0 + c];
                damping[r * n + c] = d.damping[r * n0 + c];
            }
        }
        let mut dofs = d.dofs.clone();
        let mut contacts = Vec::with_capacity(d.contacts.len());
        for contact in &d.contacts {
            let Coupling::Spring {
                attach,
                stiffness: k,
                damping: cd,
                ..
            } = &contact.coupling
            else {
                contacts.push(contact.clone());
                continue;
            };
            let w = dofs.len();
            dofs.push(Dof {
                name: WHEEL,
                mass: self.mass,
                translates: true,
            });
            let mut v = attach.clone();
            v.resize(n, 0.0);
            v[w] = -1.0;
            for r in 0..n {
                for c in 0..n {
                    stiffness[r * n + c] += k * v[r] * v[c];
                    damping[r * n + c] += cd * v[r] * v[c];
                }
            }
            let mut on_wheel = vec![0.0; n];
            on_wheel[w] = 1.0;
            contacts.push(Contact {
                offset: contact.offset,
                coupling: Coupling::Spring {
                    attach: on_wheel,
                    stiffness: contact_stiffness,
                    damping: 0.0,
                    hertz: hertz_mark,
                    rigid_wheel: None,
                },
            });
        }
        // The attach vectors of the original springs grew with the DOFs.
        VehicleDynamics {
            dofs,
            stiffness,
            damping,
            contacts,
            body: d.body,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Oscillator, VehicleModel};
    use super::*;

    /// Two masses in series on rigid ground: m on k over m_w on k_H. Their
    /// frequencies solve m m_w ω⁴ − (k m_w + (k + k_H) m) ω² + k k_H = 0
    /// (the two-DOF quarter car, e.g. Gillespie, *Fundamentals of Vehicle
    /// Dynamics*, §5), and the contact carries (m + m_w) g.
    #[test]
    fn a_wheel_under_an_oscillator_is_the_quarter_car() {
        let (m, w, mw, kh) = (400.0, 12.0, 100.0, 1.0e8);
        let o = Oscillator {
            mass: m,
            frequency: w,
            damping_ratio: 0.0,
            wheels: Wheels {
                mass: mw,
                contact_stiffness: kh,
                ..Wheels::default()
            },
        };
        let d = o.dynamics(9.81);
        let k = m * w * w;
        let (a, b, c) = (m * mw, -(k * mw + (k + kh) * m), k * kh);
        let disc = (b * b - 4.0 * a * c).sqrt();
        let mut expected = [
            ((-b - disc) / (2.0 * a)).sqrt(),
            ((-b + disc) / (2.0 * a)).sqrt(),
        ];
        expected.sort_by(f64::total_cmp);
        let got = d.rigid_ground_frequencies().unwrap();
        for (g, e) in got.iter().zip(expected) {
            assert!((g - e).abs() < 1e-9 * e, "{got:?} vs {expected:?}");
        }
        let loads = d.static_loads(9.81);
        assert!(
            (loads[0] - (m + mw) * 9.81).abs() < 1e-6 * loads[0],
            "{loads:?}"
        );
    }
}
