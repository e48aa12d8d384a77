//! The app loop, generic over the ratatui backend so the real terminal and
//! the scripted headless mode run the same code: take the worker's reports,
//! turn the tabs' wishes into jobs, draw, then wait for the next input.

use std::time::{Duration, Instant};

use ratatui::Terminal;
use ratatui::backend::Backend;
use ratatui::crossterm::event::KeyEvent;

use super::app::App;
use super::lane::{LaneStatus, Output, Request};
use super::ui;
use super::worker::Worker;

/// How long `<wait>` waits for background work before giving up.
const WAIT_LIMIT: Duration = Duration::from_secs(600);

/// What the loop reacts to next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// A key event (only presses act).
    Key(KeyEvent),
    /// Block until the worker is idle and its results are applied.
    Wait,
    /// Time passed (animation step, the demo's clock).
    Tick(Duration),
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

/// The worker a loop drives: one lane per tab.
pub type AppWorker = Worker<Output, Request>;

/// Start one lane per tab.
pub fn spawn_worker(app: &App) -> anyhow::Result<AppWorker> {
    let names: Vec<String> = app.tabs.iter().map(|t| t.title().to_lowercase()).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    Worker::spawn(&names).map_err(|e| anyhow::anyhow!("cannot start the worker threads: {e}"))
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
        terminal.draw(|frame| ui::frame::draw(frame, app))?;
        if app.quit {
            return Ok(());
        }
        match source.next(app)? {
            Input::Key(key) => app.key(key),
            Input::Wait => wait_idle(app, worker)?,
            Input::Tick(elapsed) => app.tick(elapsed),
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
    for (i, tab) in app.tabs.iter_mut().enumerate() {
        if let Some(lane) = tab.lane_mut()
            && *lane.status() == LaneStatus::Working
        {
            lane.set_progress(worker.progress(i));
        }
    }
}

/// Tell the worker what the tabs want: cancels, then each lane's job for
/// what it should show now, when it has not asked for it.
pub fn sync(app: &mut App, worker: &mut AppWorker) {
    for (i, tab) in app.tabs.iter_mut().enumerate() {
        if tab.lane_mut().is_some_and(|l| l.take_cancel()) {
            worker.cancel(i);
        }
    }
    let active = app.active;
    for (i, tab) in app.tabs.iter_mut().enumerate() {
        if let Some(job) = tab.job(&app.session, i == active) {
            let request = job.tag.clone();
            let id = worker.submit(i, job);
            if let Some(lane) = tab.lane_mut() {
                lane.submitted(id, request);
            }
        }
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
