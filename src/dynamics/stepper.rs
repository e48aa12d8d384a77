//! The interface both integration schemes implement, so one driver loop
//! (grid, cancel, progress, recording) serves them.

use super::response::VehicleSample;

/// One integration scheme, holding its state between steps.
pub trait Stepper {
    /// Advance one step of length `h` from `t`; `contact[k]` is Υ_k on the
    /// step's open interval. Returns false when a linear solve fails.
    fn step(&mut self, t: f64, h: f64, contact: &[bool]) -> bool;

    /// The window function changes at `t` from `before` to `after`: keep the
    /// relative displacement and velocity of each vehicle continuous.
    fn change_contact(&mut self, t: f64, before: &[bool], after: &[bool]);

    /// Modal displacements and vehicle samples at the current time `t`
    /// (the end of the last step), with the last step's contact flags.
    fn sample(&self, t: f64, contact: &[bool], q: &mut [f64], vehicles: &mut [VehicleSample]);

    /// The state at the last step's midpoint, where the scheme has it for free
    /// (a collocation node): fills `q` and `vehicles` and returns true. The
    /// driver folds it into the peaks, so they are sampled twice a step.
    fn sample_midpoint(
        &self,
        _t: f64,
        _contact: &[bool],
        _q: &mut [f64],
        _vehicles: &mut [VehicleSample],
    ) -> bool {
        false
    }
}

/// Two step-boundary times that are the same instant up to rounding
/// (t + h and start + (n+1)·h differ in the last bits).
pub fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}
