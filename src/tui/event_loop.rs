//! The app loop, generic over the ratatui backend so the real terminal and
//! the scripted headless mode run the same code: take the worker's reports,
//! turn the app's wishes into jobs, draw, then wait for the next input.

use std::time::{Duration, Instant};

use ratatui::Terminal;
use ratatui::backend::Backend;
use ratatui::crossterm::event::{KeyEvent, KeyEventKind};

use super::action::action_for;
use super::app::App;
use super::jobs::{self, Lane, Output};
use super::ui;
use super::worker::{Job, Worker};

/// How long `<wait>` waits for background work before giving up.
const WAIT_LIMIT: Duration = Duration::from_secs(600);

/// What the loop reacts to next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// A key event (only presses act).
    Key(KeyEvent),
    /// Block until the worker is idle and its results are applied.
    Wait,
    /// Time passed (animation step).
    Tick,
    /// Nothing to do but draw again (resize, focus, …).
    Redraw,
    /// No more input: stop.
    End,
}

/// Where inputs come from.
pub trait Source {
    /// The next input (may block, up to a tick, for a live terminal).
    fn next(&mut self, app: &App) -> anyhow::Result<Input>;
    /// Live sources take results as they arrive; scripted ones only at
    /// `<wait>`, so their frames do not depend on timing.
    fn live(&self) -> bool;
}

/// The worker a loop drives: one lane per [`Lane`].
pub type AppWorker = Worker<Output>;

/// Start the worker's lanes.
pub fn spawn_worker() -> anyhow::Result<AppWorker> {
    Worker::spawn(&Lane::NAMES).map_err(|e| anyhow::anyhow!("cannot start the worker threads: {e}"))
}

/// Run until the user quits or the source ends; the last frame stays drawn.
pub fn run<B, S>(
    terminal: &mut Terminal<B>,
    app: &mut App,
    worker: &mut AppWorker,
    source: &mut S,
) -> anyhow::Result<()>
where
    B: Backend,
    B::Error: Send + Sync + 'static,
    S: Source,
{
    loop {
        if source.live() {
            take_reports(app, worker);
        }
        sync(app, worker);
        terminal.draw(|frame| ui::draw(frame, app))?;
        if app.quit {
            return Ok(());
        }
        match source.next(app)? {
            Input::Key(key) => {
                if key.kind == KeyEventKind::Press
                    && let Some(action) = action_for(app, key)
                {
                    app.update(action);
                }
            }
            Input::Wait => wait_idle(app, worker)?,
            Input::Tick => app.tick(),
            Input::Redraw => {}
            Input::End => return Ok(()),
        }
    }
}

/// Apply every report that has arrived and refresh the gauges.
fn take_reports(app: &mut App, worker: &AppWorker) {
    for report in worker.drain() {
        app.apply_report(report);
    }
    for lane in Lane::ALL {
        if app.working(lane) {
            app.set_progress(lane, worker.progress(lane as usize));
        }
    }
}

/// Tell the worker what the app wants: cancels, then a job per lane whose
/// current request has not been asked for.
pub fn sync(app: &mut App, worker: &mut AppWorker) {
    for lane in std::mem::take(&mut app.cancels) {
        worker.cancel(lane as usize);
    }
    for (lane, request) in app.wanted() {
        let scenario = app.scenario.clone();
        let param = app.peaks_param;
        let work: super::worker::Work<Output> = match lane {
            Lane::Modes => Box::new(move |_| jobs::modes(&scenario).map(Output::Modes)),
            Lane::Frequencies => {
                Box::new(move |_| jobs::frequencies(&scenario).map(Output::Frequencies))
            }
            Lane::Response => Box::new(move |ctx| {
                jobs::response(&scenario, ctx).map(|d| Output::Response(Box::new(d)))
            }),
            Lane::Peaks => {
                Box::new(move |ctx| jobs::peaks(&scenario, param, ctx).map(Output::Peaks))
            }
        };
        let id = worker.submit(
            lane as usize,
            Job {
                generation: request.tag(),
                work,
            },
        );
        app.submitted(lane, id, request);
    }
}

/// `<wait>`: until no lane awaits a report (new jobs included), applying
/// each as it comes.
pub fn wait_idle(app: &mut App, worker: &mut AppWorker) -> anyhow::Result<()> {
    let deadline = Instant::now() + WAIT_LIMIT;
    loop {
        take_reports(app, worker);
        sync(app, worker);
        if !app.busy() {
            return Ok(());
        }
        if Instant::now() > deadline {
            anyhow::bail!(
                "<wait>: background work still running after {} s",
                WAIT_LIMIT.as_secs()
            );
        }
        if let Some(report) = worker.recv_timeout(Duration::from_millis(50)) {
            app.apply_report(report);
        }
    }
}
