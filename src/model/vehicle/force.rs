//! A constant moving force P = m g: the classical moving-load problem, no
//! dynamics of its own (Frýba, *Vibration of solids and structures under
//! moving loads*, ch. 1).

use super::dynamics::{Contact, Coupling, VehicleDynamics, VehicleModel};

/// A moving force of weight m g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Force {
    /// m, kg (the load is m g).
    pub mass: f64,
}

impl VehicleModel for Force {
    fn dynamics(&self, gravity: f64) -> VehicleDynamics {
        VehicleDynamics {
            dofs: Vec::new(),
            stiffness: Vec::new(),
            damping: Vec::new(),
            contacts: vec![Contact {
                offset: 0.0,
                coupling: Coupling::Force {
                    load: self.mass * gravity,
                },
            }],
            body: None,
        }
    }

    fn highest_frequency(&self, _gravity: f64) -> f64 {
        0.0
    }

    fn check(&self, gravity: f64) -> Option<(&'static str, String)> {
        let weight = self.mass * gravity;
        (!(weight.is_finite() && weight > 0.0))
            .then(|| ("mass", format!("the weight m_v g = {weight:e} N")))
    }
}
