//! Modes of the beam-foundation continuum for each boundary condition, and
//! their Modal Strain Energy (MSE) equivalents.

mod basis;
mod mse;
pub mod quadrature;
mod shape;
mod table;

pub use basis::{Mode, ModalBasis};
pub use mse::{mse_mode, MseMode};
pub use shape::{elastic_root, ModeShape, ShapeValues};
pub use table::{mode_table, ModeRow};
