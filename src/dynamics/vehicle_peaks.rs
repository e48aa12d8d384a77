//! Per-vehicle peaks: each vehicle's body acceleration, the rail's
//! displacement under its contacts, the range of its contact forces, and
//! the first instant one of its contacts would pull on the rail (a force
//! below zero: on a linear contact the wheel would lift, and the spring
//! keeps it in contact, docs/THEORY.md §4.3), and on Hertz contacts each
//! wheel's flights (`flight.rs`).

use serde::{Deserialize, Serialize};

use super::flight::WheelFlight;

/// Where and when a contact force first fell below zero.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Lift {
    /// The contact, front first, within its vehicle.
    pub contact: usize,
    /// t, s.
    pub time: f64,
    /// x of the contact, m.
    pub position: f64,
    /// The force, N (< 0).
    pub force: f64,
}

/// One vehicle's peaks over a run (on-span samples only; flights anywhere).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct VehiclePeaks {
    /// max |absolute acceleration| of its body while on the span, m/s²
    /// (None for a moving force).
    pub body_acceleration_peak: Option<f64>,
    /// max |u| under its contacts while on the span, m.
    pub contact_displacement_peak: f64,
    /// Smallest force of its contacts on the rail while on the span, N
    /// (None when it never reached the span).
    pub contact_force_min: Option<f64>,
    /// Largest, N.
    pub contact_force_max: Option<f64>,
    /// The first instant a contact force fell below zero, if it did.
    pub lift: Option<Lift>,
    /// Each Hertz wheel's time in the air and landings (none on linear contacts).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub wheels: Vec<WheelFlight>,
}

/// The running force range of one contact.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForceRange {
    /// (min, max) so far, N.
    pub range: Option<(f64, f64)>,
    /// The first sample below zero: (t, x, F).
    pub first_negative: Option<(f64, f64, f64)>,
}

impl ForceRange {
    /// Fold in a sample of force `f` at t, x.
    pub fn push(&mut self, t: f64, x: f64, f: f64) {
        self.range = Some(match self.range {
            Some((lo, hi)) => (lo.min(f), hi.max(f)),
            None => (f, f),
        });
        if f < 0.0 && self.first_negative.is_none() {
            self.first_negative = Some((t, x, f));
        }
    }
}

impl VehiclePeaks {
    /// Gather a vehicle's contacts' ranges (in its contact order).
    pub fn of(body: Option<f64>, displacement: f64, ranges: &[ForceRange]) -> VehiclePeaks {
        let lo = ranges
            .iter()
            .filter_map(|r| r.range.map(|r| r.0))
            .reduce(f64::min);
        let hi = ranges
            .iter()
            .filter_map(|r| r.range.map(|r| r.1))
            .reduce(f64::max);
        let lift = ranges
            .iter()
            .enumerate()
            .filter_map(|(c, r)| r.first_negative.map(|(t, x, f)| (c, t, x, f)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(contact, time, position, force)| Lift {
                contact,
                time,
                position,
                force,
            });
        VehiclePeaks {
            body_acceleration_peak: body,
            contact_displacement_peak: displacement,
            contact_force_min: lo,
            contact_force_max: hi,
            lift,
            wheels: Vec::new(),
        }
    }
}
