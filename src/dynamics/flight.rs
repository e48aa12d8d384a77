//! Wheels in the air (docs/THEORY.md §4.3): on the Hertz law a wheel's
//! contact force is exactly 0 while its compression δ ≤ 0. Per wheel, while
//! it is on the span (like every peak: the rigid ground off it, and the kink
//! where it meets the deflected rail at the span's ends, are not the
//! track's), the time spent in the air (the sample intervals with no force,
//! an interval that lifts or lands counted half), how often it lifted, where
//! it first did, and the largest landing force: the first maximum of the
//! force after each landing, the impact.

use serde::{Deserialize, Serialize};

/// One wheel's flights over a run, as the JSON reports them.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WheelFlight {
    /// The contact, front first, within its vehicle.
    pub contact: usize,
    /// Total time with no contact force, s.
    pub time_in_air_s: f64,
    /// How many times it left the rail.
    pub lift_offs: usize,
    /// The first lift-off: t (s) and x (m), if it lifted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_lift_off: Option<[f64; 2]>,
    /// The largest impact force on landing, N, if it landed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub largest_landing_force_n: Option<f64>,
}

/// The running record of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlightTracker {
    /// The last sample: t and whether the wheel was in the air.
    last: Option<(f64, bool)>,
    /// Since a landing, the largest force while it still rises.
    rising: Option<f64>,
    /// What is reported.
    pub report: WheelFlight,
}

impl FlightTracker {
    /// A tracker for contact `contact` of its vehicle.
    pub fn new(contact: usize) -> FlightTracker {
        FlightTracker {
            report: WheelFlight {
                contact,
                ..WheelFlight::default()
            },
            ..FlightTracker::default()
        }
    }

    /// Fold in the wheel's force `f` (N; 0 in the air) at t, x.
    pub fn push(&mut self, t: f64, x: f64, f: f64) {
        let air = f <= 0.0;
        let r = &mut self.report;
        if let Some((t0, was)) = self.last {
            let dt = t - t0;
            r.time_in_air_s += match (was, air) {
                (true, true) => dt,
                (true, false) | (false, true) => 0.5 * dt,
                (false, false) => 0.0,
            };
            if air && !was {
                r.lift_offs += 1;
                r.first_lift_off.get_or_insert([t, x]);
                self.finish_landing();
            }
            if was && !air {
                self.rising = Some(f);
            }
        }
        if let Some(peak) = self.rising
            && !air
        {
            if f >= peak {
                self.rising = Some(f);
            } else {
                self.finish_landing();
            }
        }
        self.last = Some((t, air));
    }

    /// The wheel is off the span: the next sample starts afresh (a landing
    /// under way is closed).
    pub fn gap(&mut self) {
        self.finish_landing();
        self.last = None;
    }

    /// Close a landing's impact (at its first maximum, a lift-off or the end).
    pub fn finish_landing(&mut self) {
        if let Some(peak) = self.rising.take() {
            let r = &mut self.report;
            r.largest_landing_force_n =
                Some(r.largest_landing_force_n.map_or(peak, |p| p.max(peak)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A force that is 0 on [1, 2] (sampled every 0.1) and then rings up to
    /// 5 and down: 1 s in the air, one lift-off at t = 1, an impact of 5.
    #[test]
    fn a_flight_and_its_landing() {
        let mut f = FlightTracker::new(0);
        for k in 0..=40 {
            let t = k as f64 * 0.1;
            let force = if t < 0.95 {
                1.0
            } else if t < 2.05 {
                0.0
            } else {
                1.0 + 4.0 * (-(t - 2.4) * (t - 2.4) * 10.0).exp()
            };
            f.push(t, 10.0 * t, force);
        }
        f.finish_landing();
        let r = f.report;
        assert!((r.time_in_air_s - 1.1).abs() < 1e-9, "{r:?}");
        assert_eq!(r.lift_offs, 1);
        assert_eq!(r.first_lift_off, Some([1.0, 10.0]));
        assert!((r.largest_landing_force_n.unwrap() - 5.0).abs() < 1e-9);
    }
}
