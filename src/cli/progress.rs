//! A progress bar on stderr, drawn only when stderr is a terminal.

use std::io::{IsTerminal, Write};
use std::sync::Mutex;

/// Draws `label [#####.....] done/total` in place on stderr.
pub struct ProgressBar {
    label: String,
    enabled: bool,
    last: Mutex<usize>,
}

impl ProgressBar {
    /// A bar that draws only if stderr is a terminal.
    pub fn new(label: &str) -> ProgressBar {
        ProgressBar {
            label: label.to_string(),
            enabled: std::io::stderr().is_terminal(),
            last: Mutex::new(usize::MAX),
        }
    }

    /// Show `done` of `total`.
    pub fn update(&self, done: usize, total: usize) {
        if !self.enabled || total == 0 {
            return;
        }
        let width = 30;
        let filled = done * width / total;
        let mut last = self.last.lock().unwrap_or_else(|e| e.into_inner());
        if *last == filled && done != total {
            return;
        }
        *last = filled;
        let bar: String = "#".repeat(filled) + &".".repeat(width - filled);
        let mut err = std::io::stderr().lock();
        let _ = write!(err, "\r{} [{bar}] {done}/{total}", self.label);
        if done == total {
            let _ = writeln!(err);
        }
        let _ = err.flush();
    }
}
