//! The scripted headless mode: the same app loop on ratatui's `TestBackend`,
//! inputs from a `--keys` script, the last frame returned as text.

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

use super::app::App;
use super::event_loop::{self, Input, Source};
use super::options::{HeadlessRun, TuiOptions};
use super::script::{self, Step};

/// Inputs from a parsed script, then the end.
struct Script {
    steps: std::vec::IntoIter<Step>,
    taken: usize,
}

impl Source for Script {
    fn next(&mut self, _app: &App) -> anyhow::Result<Input> {
        let step = self.steps.next();
        self.taken += usize::from(step.is_some());
        Ok(match step {
            Some(Step::Key(k)) => Input::Key(k),
            Some(Step::Wait) => Input::Wait,
            Some(Step::Tick) => Input::Tick(super::demo::DWELL),
            None => Input::End,
        })
    }

    fn live(&self) -> bool {
        false
    }
}

/// Drive the app with `keys` on a `width`×`height` test backend: the last
/// frame as exactly `height` lines (trailing spaces trimmed, each ending in
/// a newline), and whether (after how many steps of the script) the app quit.
pub fn session(
    options: &TuiOptions,
    width: u16,
    height: u16,
    keys: &str,
) -> anyhow::Result<HeadlessRun> {
    let (buffer, quit_after) = drive(options, width, height, keys)?;
    Ok(HeadlessRun {
        frame: buffer_text(&buffer),
        quit_after,
    })
}

/// Drive the app with `keys`; the last frame's buffer (styles included).
#[cfg(test)]
pub fn run_to_buffer(
    options: &TuiOptions,
    width: u16,
    height: u16,
    keys: &str,
) -> anyhow::Result<Buffer> {
    drive(options, width, height, keys).map(|(b, _)| b)
}

fn drive(
    options: &TuiOptions,
    width: u16,
    height: u16,
    keys: &str,
) -> anyhow::Result<(Buffer, Option<usize>)> {
    if width == 0 || height == 0 {
        anyhow::bail!("--size: {width}x{height}: the width and height must be at least 1");
    }
    let steps = script::parse(keys)?;
    let mut app = App::new(options)?;
    let mut worker = event_loop::spawn_worker(&app)?;
    let mut terminal = Terminal::new(TestBackend::new(width, height))?;
    let mut source = Script {
        steps: steps.into_iter(),
        taken: 0,
    };
    event_loop::run(&mut terminal, &mut app, &mut worker, &mut source)?;
    let quit_after = app.quit.then_some(source.taken);
    Ok((terminal.backend().buffer().clone(), quit_after))
}

/// A buffer as text lines.
pub fn buffer_text(buffer: &Buffer) -> String {
    let area = buffer.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let mut line = String::new();
        for x in area.left()..area.right() {
            line.push_str(buffer[(x, y)].symbol());
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::style::{Color, Modifier};

    fn options(no_color: bool, ascii: bool) -> TuiOptions {
        TuiOptions {
            preset: "uic60-soft".into(),
            ascii,
            no_color,
            demo: false,
        }
    }

    const EVERY_TAB: [&str; 6] = [
        "<wait>", "2 <wait>", "3 <wait>", "4 <wait>", "5 <wait>", "?",
    ];

    #[test]
    fn no_color_draws_no_colour_on_any_tab() {
        for keys in EVERY_TAB {
            let b = run_to_buffer(&options(true, false), 100, 30, keys).unwrap();
            for cell in b.content() {
                assert_eq!((cell.fg, cell.bg), (Color::Reset, Color::Reset), "{keys}");
            }
            // The selection is still visible, by reversed video.
            if keys == "<wait>" {
                assert!(
                    b.content()
                        .iter()
                        .any(|c| c.modifier.contains(Modifier::REVERSED))
                );
            }
        }
    }

    #[test]
    fn colours_are_the_16_colour_palette() {
        for keys in EVERY_TAB {
            let b = run_to_buffer(&options(false, false), 100, 30, keys).unwrap();
            for cell in b.content() {
                for c in [cell.fg, cell.bg] {
                    assert!(
                        !matches!(c, Color::Rgb(..) | Color::Indexed(_)),
                        "{keys}: {c:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn ascii_draws_only_ascii_on_any_tab() {
        for keys in EVERY_TAB {
            let text = session(&options(true, true), 100, 30, keys).unwrap().frame;
            assert!(text.is_ascii(), "{keys}\n{text}");
        }
    }
}
