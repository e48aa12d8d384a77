//! Named workloads shared by `railvib bench` and `cargo bench`: what the TUI
//! recomputes after an edit, tab by tab, and the seven studies end to end.

use super::charts::{Variant, modal_panels, mode_shapes, peak_panels};
use super::paper::{Figure, ranges, study};
use super::sweep::{DEFAULT_MAX_SWEEP_STEPS, SweepControl, SweepSpec, set_number};
use crate::dynamics::{Control, Methods, RunOptions, ScenarioRun, run_scenario};
use crate::error::Result;
use crate::modal::{ModalBasis, mode_table};
use crate::model::Scenario;

/// Modes tab: shapes and table.
pub fn modes_tab(s: &Scenario) {
    mode_shapes(s, &[s.beam.boundary], 6);
    mode_table(s, &ModalBasis::of(s));
}

/// Frequencies tab: ω, ω̃, ζ̃ against Π1 (41 points) and Π9 (61, log).
pub fn frequencies_tab(s: &Scenario) -> Result<()> {
    let v = [Variant {
        label: "current",
        scenario: s.clone(),
    }];
    modal_panels(
        &v,
        "pi1",
        "Π1",
        &SweepSpec::range("pi1", ranges::PI1, 41, false)?,
        false,
        6,
    )?;
    modal_panels(
        &v,
        "pi9",
        "Π9",
        &SweepSpec::range("pi9", ranges::PI9, 61, true)?,
        true,
        6,
    )?;
    Ok(())
}

/// Response tab: both methods with histories.
pub fn response_tab(s: &Scenario) -> Result<ScenarioRun> {
    let opts = RunOptions {
        keep_history: true,
        ..RunOptions::default()
    };
    run_scenario(s, Methods::Both, &opts, Control::default())
}

/// Peaks tab against Π3 (9 points, both methods).
pub fn peaks_tab(s: &Scenario) -> Result<()> {
    let values = SweepSpec::range("pi3", ranges::PI3, 9, false)?;
    peak_panels(
        s,
        &|s, v| set_number(s, "pi3", v),
        &values,
        "Π3",
        false,
        &RunOptions::default(),
        DEFAULT_MAX_SWEEP_STEPS,
        SweepControl::default(),
    )
    .map(|_| ())
}

/// One of the paper's figures with the default scheme.
pub fn figure(f: Figure) -> Result<()> {
    study(
        f,
        &RunOptions::default(),
        DEFAULT_MAX_SWEEP_STEPS,
        SweepControl::default(),
    )
    .map(|_| ())
}
