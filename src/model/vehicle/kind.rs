//! The vehicle kinds railvib knows: their names, as the `[[vehicles]]`
//! table spells them, and the enum of their models the scenario builds.

use serde::{Deserialize, Serialize};

use super::bogie::Bogie;
use super::car::Car;
use super::dynamics::VehicleModel;
use super::force::Force;
use super::oscillator::Oscillator;
use crate::model::named::named_options;

/// The vehicle models of the `[[vehicles]]` table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModelKind {
    /// A constant force m g.
    Force,
    /// The paper's spring-mass-dashpot oscillator.
    #[default]
    Oscillator,
    /// A two-axle bogie frame (bounce, pitch).
    Bogie,
    /// A car body on two bogies.
    Car,
}

named_options!(ModelKind { Force => "force", Oscillator => "oscillator", Bogie => "bogie", Car => "car" });

/// The vehicle kinds railvib knows, each one file of this module.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VehicleSpec {
    /// A constant moving force m g.
    Force(Force),
    /// The paper's single spring-mass-dashpot oscillator.
    Oscillator(Oscillator),
    /// A two-axle bogie: a frame in bounce and pitch on two primary suspensions.
    Bogie(Bogie),
    /// A car body in bounce and pitch on two bogies (secondary suspension).
    Car(Car),
}

impl VehicleSpec {
    /// The model behind the kind.
    pub fn model(&self) -> &dyn VehicleModel {
        match self {
            VehicleSpec::Force(v) => v,
            VehicleSpec::Oscillator(v) => v,
            VehicleSpec::Bogie(v) => v,
            VehicleSpec::Car(v) => v,
        }
    }

    /// Its kind's name (`force`, `oscillator`, `bogie`, `car`).
    pub fn kind_name(&self) -> &'static str {
        match self {
            VehicleSpec::Force(_) => ModelKind::Force.name(),
            VehicleSpec::Oscillator(_) => ModelKind::Oscillator.name(),
            VehicleSpec::Bogie(_) => ModelKind::Bogie.name(),
            VehicleSpec::Car(_) => ModelKind::Car.name(),
        }
    }
}
