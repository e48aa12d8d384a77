//! The time grid of a run and the budgets that refuse runaway work before it
//! starts: the step count (fast scheme: the tolerance's step; reference
//! scheme: the paper's rule), the dense scheme's size, and its weighted work.

use super::accuracy::{THETA_AT_1E4, accuracy_step};
use super::grid::{TimeGrid, rule_step};
use super::run::{RunOptions, Scheme};
use crate::error::{Error, Limit, Result};
use crate::modal::{ModalBasis, frequency_of_mode};
use crate::model::limits::MAX_REFERENCE_MODES;
use crate::model::{FoundationLaw, Scenario};

fn refuse(scenario: &Scenario, dt: f64, needed: String, max_steps: usize) -> Error {
    Error::Budget {
        limit: Limit::Steps,
        what: "time steps".into(),
        needed: format!(
            "{needed} (window {:.4e} s, step {dt:.3e} s)",
            scenario.duration()
        ),
        cap: max_steps.to_string(),
    }
}

/// The longest step the fast scheme could take, from the vehicles and the
/// first mode's root alone (no shapes computed): its step count is a lower
/// bound, for refusing runaway work early.
fn longest_fast_step(scenario: &Scenario) -> f64 {
    let theta = THETA_AT_1E4 * (scenario.analysis.rtol / 1e-4).cbrt();
    let mut fastest = frequency_of_mode(scenario, 1);
    for p in scenario.vehicles() {
        fastest = fastest.max(p.spec.model().highest_frequency(scenario.analysis.gravity));
    }
    let mut dt = scenario.travel_time() / 40.0;
    if fastest > 0.0 {
        dt = dt.min(theta / fastest);
    }
    scenario.analysis.max_step.map_or(dt, |cap| dt.min(cap))
}

/// Refuse a window whose count of `dt` steps is beyond any budget (a cheap
/// estimate; counts near the budget are decided on the grid itself).
fn check_count(scenario: &Scenario, dt: f64, max_steps: usize) -> Result<()> {
    let estimate = TimeGrid::count_steps(scenario, dt);
    if !estimate.is_finite() || estimate > 1e15 {
        return Err(refuse(
            scenario,
            dt,
            format!("about {estimate:.3e}"),
            max_steps,
        ));
    }
    if estimate > 1e3 * max_steps as f64 + 1e3 {
        return Err(refuse(
            scenario,
            dt,
            format!("about {estimate:.0}"),
            max_steps,
        ));
    }
    Ok(())
}

/// The grid on steps of `dt`, refused beyond `max_steps`.
fn grid_of(scenario: &Scenario, dt: f64, max_steps: usize) -> Result<TimeGrid> {
    check_count(scenario, dt, max_steps)?;
    let grid = TimeGrid::new(scenario, dt);
    if grid.steps() > max_steps {
        return Err(refuse(scenario, dt, grid.steps().to_string(), max_steps));
    }
    Ok(grid)
}

/// The time grid a scenario is run on with `basis` (its modes): the paper's
/// rule for the reference scheme, the tolerance's step for the fast one;
/// refused beyond `max_steps`.
pub fn plan_grid_with(
    scenario: &Scenario,
    scheme: Scheme,
    basis: &ModalBasis,
    max_steps: usize,
) -> Result<TimeGrid> {
    let dt = match scheme {
        Scheme::Reference => rule_step(scenario),
        Scheme::Fast => accuracy_step(scenario, basis, scenario.analysis.rtol),
    };
    grid_of(scenario, dt, max_steps)
}

/// The time grid of a run with `options`, refused when beyond its step
/// budget — before any mode shape is computed when even a lower bound of
/// the count is.
pub fn plan_grid(scenario: &Scenario, options: &RunOptions) -> Result<TimeGrid> {
    match options.scheme {
        Scheme::Reference => grid_of(scenario, rule_step(scenario), options.max_steps),
        Scheme::Fast => {
            check_count(scenario, longest_fast_step(scenario), options.max_steps)?;
            let basis = ModalBasis::of(scenario);
            plan_grid_with(scenario, Scheme::Fast, &basis, options.max_steps)
        }
    }
}

/// Refuse the dense reference scheme beyond [`MAX_REFERENCE_MODES`].
pub fn check_scheme_size(scenario: &Scenario, scheme: Scheme) -> Result<()> {
    if scheme == Scheme::Reference && scenario.analysis.modes > MAX_REFERENCE_MODES {
        return Err(Error::Budget {
            limit: Limit::ReferenceModes,
            what: crate::model::fields::MODES.path.into(),
            needed: format!("{} modes", scenario.analysis.modes),
            cap: format!(
                "{MAX_REFERENCE_MODES} modes with the reference scheme (the dense scheme costs O(m³) a step)"
            ),
        });
    }
    Ok(())
}

/// A step of the dense reference scheme costs about this many fast-scheme
/// steps at the paper's size (3m + 2 = 38 states), and grows as the cube of
/// the state size: the step budget counts it so.
pub const REFERENCE_STEP_WEIGHT: f64 = 60.0;

/// Steps of the grid, in fast-scheme step equivalents at the paper's size
/// (3m + 2 = 38 states) for the budget: a fast step costs in proportion to
/// the state size, and its check at twice the step adds half; a dense
/// reference step costs as its cube.
pub fn work_steps(scenario: &Scenario, scheme: Scheme, steps: usize) -> f64 {
    let gravity = scenario.analysis.gravity;
    let vehicle_dofs: usize = scenario
        .vehicles()
        .iter()
        .map(|p| p.spec.model().dynamics(gravity).len())
        .sum();
    let n = 2 * vehicle_dofs
        + (2 + scenario.foundation.internal_form().branches.len()) * scenario.analysis.modes;
    let size = n as f64 / 38.0;
    match scheme {
        Scheme::Fast => 1.5 * steps as f64 * size.max(1.0),
        Scheme::Reference => steps as f64 * REFERENCE_STEP_WEIGHT * size.powi(3),
    }
}

/// Refuse a run whose work (steps, weighted for the reference scheme) exceeds `max_steps`.
pub fn check_work(
    scenario: &Scenario,
    scheme: Scheme,
    steps: usize,
    max_steps: usize,
) -> Result<()> {
    let work = work_steps(scenario, scheme, steps);
    if scheme == Scheme::Reference && work > max_steps as f64 {
        return Err(Error::Budget {
            limit: Limit::ReferenceWork,
            what: "reference-scheme work".into(),
            needed: format!(
                "{work:.0} step equivalents ({steps} steps, each ≈ {:.0}× a fast-scheme step at this size)",
                work / steps.max(1) as f64
            ),
            cap: max_steps.to_string(),
        });
    }
    Ok(())
}
