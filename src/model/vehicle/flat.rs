//! A wheel flat (docs/THEORY.md §4.3), `[[track.defects]]` of kind `flat`: a
//! flat of length ℓ and depth d on the wheel of one axle, which meets the rail once a revolution, every 2πR of
//! travel. Under that wheel only, the irregularity gains the versed sine
//!   r = (d/2)(1 − cos(2π s/ℓ)),  s = (x − x_f) mod 2πR < ℓ,
//! with d = ℓ²/(16 R) unless given: the rounded flat of Newton & Clark
//! (*J. Mech. Eng. Sci.* 21, 1979) and Dukkipati & Dong (*Veh. Syst. Dyn.*
//! 31, 1999). x_f is where one of its impacts begins.

/// The rolling radius of a new 920 mm wheel, m.
pub const STANDARD_WHEEL_RADIUS: f64 = 0.46;

/// A flat on one wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelFlat {
    /// ℓ, m.
    pub length: f64,
    /// d, m (0: ℓ²/(16 R)).
    pub depth: f64,
    /// x_f, m.
    pub position: f64,
    /// R, m.
    pub radius: f64,
}

impl WheelFlat {
    /// d, m: as given, or the rounded flat's ℓ²/(16 R).
    pub fn depth(&self) -> f64 {
        if self.depth > 0.0 {
            self.depth
        } else {
            self.length * self.length / (16.0 * self.radius)
        }
    }

    /// 2πR, m: the travel between two impacts.
    pub fn circumference(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.radius
    }

    /// (r, r′) under the wheel when it is at x: m and m/m.
    pub fn at(&self, x: f64) -> (f64, f64) {
        let [r, slope, _] = self.values(x);
        (r, slope)
    }

    /// [r, r′, r″] under the wheel when it is at x.
    pub fn values(&self, x: f64) -> [f64; 3] {
        let s = (x - self.position).rem_euclid(self.circumference());
        versed_sine(self.depth(), self.length, s)
    }
}

/// [r, r′, r″] of r = (d/2)(1 − cos(2π s/ℓ)) on 0 ≤ s ≤ ℓ, 0 elsewhere: a
/// wheel flat's profile and a cosine dip's.
pub fn versed_sine(depth: f64, length: f64, s: f64) -> [f64; 3] {
    if !(0.0..=length).contains(&s) {
        return [0.0; 3];
    }
    let k = 2.0 * std::f64::consts::PI / length;
    let (sin, cos) = (k * s).sin_cos();
    let half = 0.5 * depth;
    [half * (1.0 - cos), half * k * sin, half * k * k * cos]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 50 mm flat on a 0.46 m wheel is 0.34 mm deep (ℓ²/16R), at the
    /// middle of every impact, one revolution apart, and 0 between.
    #[test]
    fn a_flat_repeats_every_revolution() {
        let f = WheelFlat {
            length: 0.05,
            depth: 0.0,
            position: 2.0,
            radius: 0.46,
        };
        assert!((f.depth() - 0.05f64.powi(2) / (16.0 * 0.46)).abs() < 1e-15);
        let turn = 2.0 * std::f64::consts::PI * 0.46;
        for k in [-1.0, 0.0, 1.0, 3.0] {
            let mid = 2.0 + k * turn + 0.025;
            assert!((f.at(mid).0 - f.depth()).abs() < 1e-12, "{k}");
            assert_eq!(f.at(mid + 0.1), (0.0, 0.0));
        }
    }
}
