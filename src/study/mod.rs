//! The parametric studies behind every chart: one definition of each study,
//! sweeps of any parameter, the paper's Section-6 figures, what each view of
//! a scenario computes, and their rendering as SVG.

pub mod charts;
mod contour;
pub mod definitions;
mod figure;
pub mod grid;
pub mod heatmap;
pub mod merge;
pub mod mse_speed;
pub mod paper;
mod receptance;
pub mod shard;
mod svg;
pub mod sweep;
pub mod verify;
pub mod views;
pub mod workload;

pub use definitions::{PEAK_STUDIES, PeakStudy};
pub use figure::{LineStyle, Panel, Series, Study};
pub use grid::{GridPoint, GridSpec, PeakGrid, grid_peaks};
pub use merge::{ShardPart, merge_shards};
pub use paper::{Figure, study};
pub use receptance::receptance_study;
pub use shard::Shard;
pub use svg::study_svg;
pub use sweep::{
    DEFAULT_MAX_SWEEP_STEPS, ModePoint, ModeSweep, PeakPoint, PeakSweep, PointRuns, Sweep,
    SweepControl, SweepSpec, sweep_modes, sweep_modes_shard, sweep_peaks, sweep_peaks_shard,
};
