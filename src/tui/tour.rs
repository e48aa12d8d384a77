//! The demo tour driving the app: it starts and stops, and its clock moves
//! it from stop to stop (the stops and their captions are `demo.rs`).

use std::time::Duration;

use super::app::App;
use super::demo::{DWELL, Demo, TOUR};
use super::lane::LaneStatus;
use super::session::LoadedPreset;

impl App {
    /// Start the tour at its first stop.
    pub fn start_demo(&mut self) {
        self.demo = Some(Demo {
            at: 0,
            shown: Duration::ZERO,
        });
        self.go_to_stop(0);
    }

    /// End the tour: the controls are the user's.
    pub fn stop_demo(&mut self) {
        self.demo = None;
        self.session
            .info("demo stopped: the controls are yours (? lists every key)");
    }

    fn go_to_stop(&mut self, at: usize) {
        let stop = TOUR[at % TOUR.len()];
        if self.session.preset.name != stop.preset {
            match crate::model::preset::load_preset(stop.preset) {
                Ok(scenario) => {
                    self.session.preset = LoadedPreset {
                        source: stop.preset.into(),
                        name: stop.preset.into(),
                        original: scenario.clone(),
                    };
                    self.session.set_scenario(scenario);
                }
                Err(e) => self.session.error(format!("demo: {e}")),
            }
        }
        if let Some(i) = self.tab_named(stop.tab) {
            self.active = i;
        }
    }

    /// The demo's clock: a stop's time counts once its results are shown;
    /// a tick of [`DWELL`] or more (a script's `<tick>`) moves on at once.
    pub fn demo_tick(&mut self, elapsed: Duration) {
        let Some(mut demo) = self.demo else { return };
        let working = self
            .tab()
            .lane()
            .is_some_and(|l| *l.status() == LaneStatus::Working || l.awaiting());
        if !working {
            demo.shown += elapsed;
        }
        if elapsed >= DWELL || demo.shown >= DWELL {
            demo = Demo {
                at: (demo.at + 1) % TOUR.len(),
                shown: Duration::ZERO,
            };
            self.go_to_stop(demo.at);
        }
        self.demo = Some(demo);
    }
}
