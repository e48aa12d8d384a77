//! State-space assembly, the two integration schemes, and what a run records.
//!
//! [`DynamicModel`] holds the coupled system for one method (exact or MSE);
//! [`TimeGrid`] is the paper's step rule on event-aligned segments;
//! [`simulate`] steps a model with the paper's scheme ([`Scheme::Reference`])
//! or the structured one ([`Scheme::Fast`]) and returns peaks and, when asked,
//! histories; [`run_scenario`] does both methods on one grid.

mod fast;
mod gemm;
mod grid;
mod lu;
mod model;
pub mod phi;
mod reference;
mod response;
mod run;
mod stepper;

pub use grid::{Segment, TimeGrid, rule_step};
pub use model::{BranchRate, DynamicModel, Method, ModeParameters, VehicleModel};
pub use response::{History, Peaks, SPAN_POINTS, VehicleSample};
pub use run::{
    Control, DEFAULT_MAX_STEPS, MAX_REFERENCE_MODES, Methods, RunOptions, RunReport, RunResult,
    RunSummary, ScenarioRun, Scheme, check_scheme_size, check_work, plan_grid, run_scenario,
    simulate, work_steps,
};
