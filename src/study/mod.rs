//! The parametric studies behind every chart: sweeps of any parameter, the
//! paper's Section-6 figures, and their rendering as SVG.

pub mod charts;
mod figure;
pub mod paper;
mod svg;
pub mod sweep;

pub use figure::{LineStyle, Panel, Series, Study};
pub use paper::{study, Figure};
pub use svg::study_svg;
pub use sweep::{
    sweep_modes, sweep_peaks, ModePoint, ModeSweep, PeakPoint, PeakSweep, SweepControl, SweepSpec,
    DEFAULT_MAX_SWEEP_STEPS,
};
