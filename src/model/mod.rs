//! What the user describes: beam, foundation, vehicles, transit and analysis
//! options ([`Scenario`]), the presets they come from, their validation, the
//! `--set` language and the paper's dimensionless groups Π1 … Π9.

mod foundation;
pub mod pi;
pub mod preset;
mod scenario;
pub mod set;
pub mod suggest;
mod validate;

pub use pi::{PiGroups, Scales};
pub use scenario::*;
pub use validate::{MAX_BRANCHES, MAX_MODES, MAX_SPEED, MAX_VEHICLES};
