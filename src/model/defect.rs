//! Local defects of the rail's surface, `[[track.defects]]`, added to the
//! irregularity r(x) under every wheel (positive down, like u; docs/THEORY.md §4.3):
//! - `dip`: a dipped joint or a local settlement of depth d over a length ℓ
//!   from x_0, r = (d/2)(1 − cos(2π (x − x_0)/ℓ)) on [x_0, x_0 + ℓ];
//! - `step`: the rail level drops by d at x_0 (a stepped joint; d < 0 rises),
//!   r = d for x ≥ x_0;
//! - `flat`: a flat on one wheel (`vehicle`, `axle`), met once a revolution
//!   under that wheel only (`vehicle/flat.rs`).

use serde::{Deserialize, Serialize};

use super::named::named_options;
use super::vehicle::{STANDARD_WHEEL_RADIUS, WheelFlat, versed_sine};

/// The most `[[track.defects]]` a scenario may have.
pub const MAX_DEFECTS: usize = 32;

/// The shapes of a defect.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DefectKind {
    /// A cosine dip.
    #[default]
    Dip,
    /// A step in the rail level.
    Step,
    /// A flat on a vehicle's wheel.
    Flat,
}

named_options!(DefectKind { Dip => "dip", Step => "step", Flat => "flat" });

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

fn is_first(v: &usize) -> bool {
    *v == 0
}

fn standard_radius() -> f64 {
    STANDARD_WHEEL_RADIUS
}

fn is_standard_radius(v: &f64) -> bool {
    *v == STANDARD_WHEEL_RADIUS
}

/// One item of `[[track.defects]]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Defect {
    /// Its shape.
    pub kind: DefectKind,
    /// d, m: how far the rail is lower at the dip's bottom or after the
    /// step; a flat's depth (0: ℓ²/(16 R), a rounded flat).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub depth: f64,
    /// ℓ, m: the dip's or the flat's length (a step has none).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub length: f64,
    /// x_0, m from the beam's left end: where it begins (a flat: where one
    /// of its strikes begins; they repeat every 2πR).
    pub position: f64,
    /// A flat: the vehicle, in the run's order (0 the lead one).
    #[serde(default, skip_serializing_if = "is_first")]
    pub vehicle: usize,
    /// A flat: the axle, 0 the front one.
    #[serde(default, skip_serializing_if = "is_first")]
    pub axle: usize,
    /// A flat: the wheel's rolling radius R, m.
    #[serde(
        default = "standard_radius",
        skip_serializing_if = "is_standard_radius"
    )]
    pub wheel_radius: f64,
}

impl Default for Defect {
    fn default() -> Defect {
        Defect {
            kind: DefectKind::Dip,
            depth: 0.0,
            length: 0.0,
            position: 0.0,
            vehicle: 0,
            axle: 0,
            wheel_radius: STANDARD_WHEEL_RADIUS,
        }
    }
}

impl Defect {
    /// The flat it stands for, if it is one.
    pub fn flat(&self) -> Option<WheelFlat> {
        (self.kind == DefectKind::Flat).then_some(WheelFlat {
            length: self.length,
            depth: self.depth,
            position: self.position,
            radius: self.wheel_radius,
        })
    }

    /// (r, r′) at x under every wheel: m and m/m (0 for a flat, which only
    /// its wheel meets).
    pub fn at(&self, x: f64) -> (f64, f64) {
        let [r, slope, _] = self.values(x);
        (r, slope)
    }

    /// [r, r′, r″] at x under every wheel (a step's r″ is a jump, not in it).
    pub fn values(&self, x: f64) -> [f64; 3] {
        let s = x - self.position;
        match self.kind {
            DefectKind::Dip => versed_sine(self.depth, self.length, s),
            DefectKind::Step => [if s >= 0.0 { self.depth } else { 0.0 }, 0.0, 0.0],
            DefectKind::Flat => [0.0; 3],
        }
    }

    /// The wavelength it forces the wheels at, m: a dip's or a flat's
    /// length (a step has none: the contact's own frequency sets the step).
    pub fn wavelength(&self) -> Option<f64> {
        (self.kind != DefectKind::Step).then_some(self.length)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dip is 0 at both ends, d at its middle, with a slope that is the
    /// derivative of its value; the step is d after x_0 and 0 before.
    #[test]
    fn a_dip_and_a_step_have_their_shapes() {
        let dip = Defect {
            kind: DefectKind::Dip,
            depth: 2e-3,
            length: 1.0,
            position: 3.0,
            ..Defect::default()
        };
        assert_eq!(dip.at(2.9), (0.0, 0.0));
        assert!(dip.at(3.0).0.abs() < 1e-18 && dip.at(4.0).0.abs() < 1e-15);
        assert!((dip.at(3.5).0 - 2e-3).abs() < 1e-15);
        let e = 1e-6;
        let fd = (dip.at(3.3 + e).0 - dip.at(3.3 - e).0) / (2.0 * e);
        assert!((fd - dip.at(3.3).1).abs() < 1e-8);
        let step = Defect {
            kind: DefectKind::Step,
            depth: 1e-3,
            length: 0.0,
            position: 1.0,
            ..Defect::default()
        };
        assert_eq!(step.at(0.99), (0.0, 0.0));
        assert_eq!(step.at(1.0), (1e-3, 0.0));
    }
}
