//! The time grid: the paper's step rule (§4.2) on segments that end where a
//! vehicle enters or leaves the span, so no step straddles a jump of the
//! window function Υ.
//!
//! Δt ≤ min{ (2π/ω_v)/8, (2π/ω_m)/8, τ_min/5, T_tr/50 } (docs/THEORY.md §6), with
//! ω_m the highest exact modal frequency, and at most the scenario's maximum step.
//! Each segment of length T_s takes ⌈T_s/Δt⌉ equal steps.

use std::f64::consts::PI;

use crate::modal::highest_frequency;
use crate::model::{FoundationLaw, Scenario};

/// A run of equal steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start time, s.
    pub start: f64,
    /// Step length, s.
    pub step: f64,
    /// Number of steps.
    pub steps: usize,
}

/// The whole window as segments of equal steps.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeGrid {
    /// The segments, in time order (each step at most the rule's).
    pub segments: Vec<Segment>,
}

/// The paper's step rule for a scenario (exact frequencies, all branches and
/// vehicles), capped by the scenario's maximum step. Cheap: only the highest mode's
/// characteristic root is solved.
pub fn rule_step(scenario: &Scenario) -> f64 {
    let mut dt = scenario.travel_time() / 50.0;
    for p in scenario.vehicles() {
        let w = p.spec.model().highest_frequency(scenario.analysis.gravity);
        if w > 0.0 {
            dt = dt.min(2.0 * PI / w / 8.0);
        }
    }
    let w_r = scenario.irregularity_frequency();
    if w_r > 0.0 {
        dt = dt.min(2.0 * PI / w_r / 8.0);
    }
    let w_m = highest_frequency(scenario);
    if w_m > 0.0 {
        dt = dt.min(2.0 * PI / w_m / 8.0);
    }
    for b in &scenario.foundation.internal_form().branches {
        dt = dt.min(b.relaxation_time / 5.0);
    }
    if let Some(cap) = scenario.analysis.max_step {
        dt = dt.min(cap);
    }
    dt
}

/// Where each contact point is behind x = 0 at t = 0, m.
fn contact_offsets(scenario: &Scenario) -> Vec<f64> {
    let g = scenario.analysis.gravity;
    scenario
        .vehicles()
        .iter()
        .flat_map(|p| {
            let d = p.spec.model().dynamics(g);
            d.contacts
                .into_iter()
                .map(move |c| p.offset + c.offset)
                .collect::<Vec<_>>()
        })
        .collect()
}

impl TimeGrid {
    /// Segments of `[0, duration]` split at every entry and exit, with steps ≤ `dt`.
    pub fn new(scenario: &Scenario, dt: f64) -> TimeGrid {
        let duration = scenario.duration();
        let transit = scenario.transit;
        let mut breaks: Vec<f64> = vec![0.0, duration];
        for offset in contact_offsets(scenario) {
            for d in [offset, offset + scenario.beam.length] {
                if let Some(t) = transit.time_at(d).filter(|&t| t > 0.0 && t < duration) {
                    breaks.push(t);
                }
            }
        }
        // A train that stops: its motion's law changes there.
        if let Some(t) = transit.stop_time().filter(|&t| t > 0.0 && t < duration) {
            breaks.push(t);
        }
        breaks.sort_by(f64::total_cmp);
        breaks.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * duration);
        let segments = breaks
            .windows(2)
            .map(|w| {
                let len = w[1] - w[0];
                let steps = ((len / dt) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
                Segment {
                    start: w[0],
                    step: len / steps as f64,
                    steps,
                }
            })
            .collect();
        TimeGrid { segments }
    }

    /// Steps the grid would take for `[0, duration]` and step `dt`, without building it
    /// (for refusing runaway work before it starts).
    pub fn count_steps(scenario: &Scenario, dt: f64) -> f64 {
        let segments = 2 * contact_offsets(scenario).len() + 2;
        (scenario.duration() / dt).ceil() + segments as f64
    }

    /// Total number of steps.
    pub fn steps(&self) -> usize {
        self.segments.iter().map(|s| s.steps).sum()
    }

    /// The largest step used, s.
    pub fn max_step(&self) -> f64 {
        self.segments.iter().map(|s| s.step).fold(0.0, f64::max)
    }
}
