//! The parametric studies behind every chart: sweeps of any parameter, the
//! paper's Section-6 figures, and their rendering as SVG.

pub mod charts;
mod figure;
pub mod paper;
mod svg;
pub mod sweep;
pub mod workload;

pub use figure::{LineStyle, Panel, Series, Study};
pub use paper::{Figure, study};
pub use svg::study_svg;
pub use sweep::{
    DEFAULT_MAX_SWEEP_STEPS, ModePoint, ModeSweep, PeakPoint, PeakSweep, SweepControl, SweepSpec,
    sweep_modes, sweep_peaks,
};
