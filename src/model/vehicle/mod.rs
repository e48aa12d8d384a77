//! Vehicle models: each kind of vehicle describes itself as a small linear
//! system — its degrees of freedom with their masses, its internal springs
//! and dashpots, and its contact points with the rail — and the steppers
//! assemble every kind from that description alone ([`VehicleDynamics`],
//! docs/THEORY.md §4). An unsprung wheel is one more DOF on a linearised
//! Hertz contact spring (`wheel.rs`).
//!
//! A new kind is one file here implementing [`VehicleModel`] plus a variant
//! of [`VehicleSpec`] and of [`ModelKind`] (`kind.rs`; see
//! docs/ARCHITECTURE.md).
//!
//! This file only declares the files and re-exports what other layers use;
//! the files import each other by name (`super::dynamics::…`).

mod bogie;
mod car;
mod contact;
mod dynamics;
mod entry;
mod flat;
mod force;
mod kind;
mod oscillator;
mod wheel;

pub use bogie::Bogie;
pub use car::Car;
pub use contact::{ContactLaw, hertz_force, hertz_secant_stiffness};
pub use dynamics::{Contact, Coupling, Dof, VehicleDynamics, VehicleModel, check_stands};
pub use entry::VehicleEntry;
pub use flat::{STANDARD_WHEEL_RADIUS, WheelFlat, versed_sine};
pub use force::Force;
pub use kind::{ModelKind, VehicleSpec};
pub use oscillator::Oscillator;
pub use wheel::{WHEEL, Wheels};
