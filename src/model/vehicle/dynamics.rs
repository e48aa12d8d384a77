//! What every vehicle model gives the steppers: its degrees of freedom with
//! their masses, its internal stiffness and damping, its contacts with the
//! rail (docs/THEORY.md §4), and the checks every kind shares.

use nalgebra::{DMatrix, DVector};

/// One degree of freedom of a vehicle: a displacement (m, positive down) or
/// a rotation (rad), with its mass or inertia.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dof {
    /// What it is ("bounce", "pitch").
    pub name: &'static str,
    /// Mass (kg) or moment of inertia (kg m²).
    pub mass: f64,
    /// A vertical translation, on which gravity acts (else a rotation).
    pub translates: bool,
}

/// How a contact point acts on the rail.
#[derive(Debug, Clone, PartialEq)]
pub enum Coupling {
    /// A constant force (a moving load with no dynamics), N.
    Force {
        /// The load, N (positive down).
        load: f64,
    },
    /// A spring k and dashpot c between a point of the vehicle and the rail
    /// surface under it: force F = k (aᵀy − u − r) + c (aᵀẏ − u̇ − ṙ), u the
    /// rail and r the irregularity under it (docs/THEORY.md §4).
    Spring {
        /// aᵀ: which combination of the DOFs sits above the contact.
        attach: Vec<f64>,
        /// k, N/m.
        stiffness: f64,
        /// c, N s/m.
        damping: f64,
        /// Some(C_H): a wheel's Hertz contact F = C_H max(δ, 0)^{3/2}
        /// (`contact.rs`); `stiffness` is then its secant at the static load
        /// and `damping` 0.
        hertz: Option<f64>,
        /// Some(m_w): an unsprung wheel of mass m_w rides the rail rigidly
        /// under the spring (w = u + r), so the rail feels F + m_w (g − ẅ).
        rigid_wheel: Option<f64>,
    },
}

/// One contact point.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// Distance behind the vehicle's front contact, m.
    pub offset: f64,
    /// What it is.
    pub coupling: Coupling,
}

/// A vehicle as the steppers assemble it:
/// M ÿ + C ẏ + K y = M g_t − Σ_c a_c F_c (diagonal M; K and C the internal
/// springs and dashpots only; g_t gravity on the translations; F_c the
/// spring contacts' forces).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleDynamics {
    /// The degrees of freedom (none for a moving force).
    pub dofs: Vec<Dof>,
    /// Internal stiffness between DOFs, row-major n×n.
    pub stiffness: Vec<f64>,
    /// Internal damping between DOFs, row-major n×n.
    pub damping: Vec<f64>,
    /// The contact points, front first.
    pub contacts: Vec<Contact>,
    /// The DOF whose absolute acceleration is reported (the car or mass body).
    pub body: Option<usize>,
}

impl VehicleDynamics {
    /// Number of degrees of freedom.
    pub fn len(&self) -> usize {
        self.dofs.len()
    }

    /// True for a vehicle with no dynamics of its own (moving forces).
    pub fn is_empty(&self) -> bool {
        self.dofs.is_empty()
    }

    /// K_tot = K + Σ_c k_c a_c a_cᵀ: the stiffness on rigid ground (with a
    /// Hertz contact's secant k: what holds the static weight).
    pub fn rigid_ground_stiffness(&self) -> DMatrix<f64> {
        self.ground_stiffness(false)
    }

    /// K_tot with each Hertz contact's secant (`tangent` false) or tangent
    /// (3/2 of it, true: what small vibrations about the rest state feel).
    fn ground_stiffness(&self, tangent: bool) -> DMatrix<f64> {
        let n = self.len();
        let mut k = DMatrix::from_row_slice(n, n, &self.stiffness);
        for c in &self.contacts {
            if let Coupling::Spring {
                attach,
                stiffness,
                hertz,
                ..
            } = &c.coupling
            {
                let a = DVector::from_column_slice(attach);
                let factor = if tangent && hertz.is_some() { 1.5 } else { 1.0 };
                k += &a * a.transpose() * (*stiffness * factor);
            }
        }
        k
    }

    /// The natural frequencies on rigid ground, rad/s, lowest first:
    /// ω² the eigenvalues of M^{-1/2} K_tot M^{-1/2} (Hertz contacts at their
    /// tangent stiffness about the rest state). None when one is not a
    /// finite positive number (a mechanism or an overflow).
    pub fn rigid_ground_frequencies(&self) -> Option<Vec<f64>> {
        let n = self.len();
        if n == 0 {
            return Some(Vec::new());
        }
        let k = self.ground_stiffness(true);
        let inv_sqrt: Vec<f64> = self.dofs.iter().map(|d| 1.0 / d.mass.sqrt()).collect();
        let a = DMatrix::from_fn(n, n, |r, c| k[(r, c)] * inv_sqrt[r] * inv_sqrt[c]);
        if a.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let mut w2: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
        w2.sort_by(f64::total_cmp);
        w2.iter()
            .all(|v| v.is_finite() && *v > 0.0)
            .then(|| w2.iter().map(|v| v.sqrt()).collect())
    }

    /// The rear contact's distance behind the front one, m.
    pub fn length(&self) -> f64 {
        self.contacts.iter().map(|c| c.offset).fold(0.0, f64::max)
    }

    /// The static load of each contact on rigid ground, N: the spring's
    /// compression under the weight, k aᵀy_0 with K_tot y_0 = M g_t (and a
    /// rigid wheel's weight m_w g), or the constant force.
    pub fn static_loads(&self, gravity: f64) -> Vec<f64> {
        let n = self.len();
        let rest = if n == 0 {
            DVector::zeros(0)
        } else {
            let weight = DVector::from_fn(n, |r, _| {
                let d = &self.dofs[r];
                if d.translates { d.mass * gravity } else { 0.0 }
            });
            self.rigid_ground_stiffness()
                .lu()
                .solve(&weight)
                .unwrap_or_else(|| DVector::zeros(n))
        };
        self.contacts
            .iter()
            .map(|c| match &c.coupling {
                Coupling::Force { load } => *load,
                Coupling::Spring {
                    attach,
                    stiffness,
                    rigid_wheel,
                    ..
                } => {
                    stiffness
                        * attach
                            .iter()
                            .zip(rest.iter())
                            .map(|(a, y)| a * y)
                            .sum::<f64>()
                        + rigid_wheel.unwrap_or(0.0) * gravity
                }
            })
            .collect()
    }
}

/// What every vehicle kind provides.
pub trait VehicleModel {
    /// The linear system; `gravity` (m/s²) sets the loads of force contacts.
    fn dynamics(&self, gravity: f64) -> VehicleDynamics;

    /// The highest natural frequency on rigid ground under `gravity` (m/s²;
    /// a Hertz contact stiffens with its load), rad/s (0 without DOFs): what
    /// the time step must resolve.
    fn highest_frequency(&self, gravity: f64) -> f64 {
        self.dynamics(gravity)
            .rigid_ground_frequencies()
            .and_then(|w| w.last().copied())
            .unwrap_or(0.0)
    }

    /// Derived values that overflow or vanish although each input was fine:
    /// `(parameter, message)` of the first one found.
    fn check(&self, gravity: f64) -> Option<(&'static str, String)>;
}

/// The check every kind with DOFs shares: finite positive weights, and a
/// vehicle that stands on rigid ground (every rigid-ground frequency a
/// finite positive number; `stiffness` names the parameter to blame).
pub fn check_stands(
    model: &dyn VehicleModel,
    gravity: f64,
    mass: (&'static str, f64),
    stiffness: &'static str,
) -> Option<(&'static str, String)> {
    let weight = mass.1 * gravity;
    if !(weight.is_finite() && weight > 0.0) {
        return Some((mass.0, format!("the weight m g = {weight:e} N")));
    }
    let d = model.dynamics(gravity);
    let loads = d.static_loads(gravity);
    match d.rigid_ground_frequencies() {
        Some(w) if loads.iter().all(|f| f.is_finite()) && w.iter().all(|w| w.is_finite()) => None,
        Some(w) => Some((
            stiffness,
            format!(
                "rigid-ground frequencies {} rad/s, static contact loads {} N",
                listed(&w),
                listed(&loads)
            ),
        )),
        None => Some((
            stiffness,
            "a mode without stiffness or one that overflows on rigid ground".into(),
        )),
    }
}

/// Numbers in e-notation, comma separated.
fn listed(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(|v| format!("{v:.3e}")).collect();
    parts.join(", ")
}
