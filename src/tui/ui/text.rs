//! Text that never ends in half a word: lines of whole items (hint lines,
//! titles, status lines) that drop the items that do not fit, and styled
//! text wrapped at word boundaries (error panels, notices, the Field box).

use ratatui::style::Style;
use ratatui::text::{Line, Span};

/// The width of `items` side by side, `sep` columns between them.
pub fn width_of(items: &[Item], sep: usize) -> usize {
    let inner: usize = items.iter().map(item_width).sum();
    inner + sep * items.len().saturating_sub(1)
}

/// The width of a text on screen.
pub fn width(text: &str) -> usize {
    Span::raw(text).width()
}

/// One item of a line: spans that are shown whole or not at all.
pub type Item = Vec<Span<'static>>;

fn item_width(item: &Item) -> usize {
    item.iter().map(|s| width(&s.content)).sum()
}

/// The items that fit in `max` columns, in order, joined by `sep`: an item
/// that does not fit is dropped whole (and so is every later one, so the
/// line keeps its order). The first `keep` items are kept even when the
/// line must then be cut (cut at a word, ending in "…").
pub fn fit(items: Vec<Item>, sep: Span<'static>, max: usize, keep: usize) -> Line<'static> {
    let sep_w = width(&sep.content);
    let mut spans: Vec<Span<'static>> = Vec::new();
    let mut used = 0;
    for (i, item) in items.into_iter().enumerate() {
        let gap = if spans.is_empty() { 0 } else { sep_w };
        let w = item_width(&item) + gap;
        if used + w > max {
            let room = max.saturating_sub(used + gap);
            if i < keep.max(1) && room > 1 {
                if gap > 0 {
                    spans.push(sep);
                }
                spans.extend(clip_spans(item, room));
            }
            break;
        }
        if !spans.is_empty() {
            spans.push(sep.clone());
        }
        spans.extend(item);
        used += w;
    }
    Line::from(spans)
}

/// `text` cut to `max` columns at a word boundary, with "…" when cut.
pub fn clip(text: &str, max: usize) -> String {
    if width(text) <= max {
        return text.to_string();
    }
    let mut out = String::new();
    for word in text.split_inclusive(' ') {
        if width(&out) + width(word.trim_end()) + 1 > max {
            break;
        }
        out.push_str(word);
    }
    let out = out.trim_end().trim_end_matches([',', ';', ':']);
    if out.is_empty() {
        // One long word: cut it by characters.
        let mut cut: String = String::new();
        for c in text.chars() {
            if width(&cut) + 2 > max {
                break;
            }
            cut.push(c);
        }
        return format!("{cut}…");
    }
    format!("{out}…")
}

fn clip_spans(item: Item, max: usize) -> Vec<Span<'static>> {
    let style = item.first().map_or(Style::default(), |s| s.style);
    let text: String = item.iter().map(|s| s.content.as_ref()).collect();
    vec![Span::styled(clip(&text, max), style)]
}

/// Styled text wrapped at word boundaries into lines of at most `max`
/// columns (a word longer than a line is broken by characters).
pub fn wrap(spans: Vec<Span<'static>>, max: usize) -> Vec<Line<'static>> {
    let max = max.max(1);
    let mut lines: Vec<Line<'static>> = Vec::new();
    let mut line: Vec<Span<'static>> = Vec::new();
    let mut used = 0;
    for span in spans {
        for word in span.content.split_inclusive(' ') {
            let w = width(word.trim_end());
            if used + w > max && used > 0 {
                lines.push(Line::from(std::mem::take(&mut line)));
                used = 0;
            }
            let mut word = word.to_string();
            while width(&word) > max {
                let head: String = word.chars().take(max).collect();
                word = word.chars().skip(max).collect();
                lines.push(Line::from(Span::styled(head, span.style)));
            }
            used += width(&word);
            line.push(Span::styled(word, span.style));
        }
    }
    if !line.is_empty() {
        lines.push(Line::from(line));
    }
    lines
}

/// A frame's title: whole items only, a space either side.
pub fn title(
    theme: &crate::tui::theme::Theme,
    items: Vec<Item>,
    frame_width: u16,
) -> Line<'static> {
    let mut line = fit(
        items,
        Span::raw(" "),
        frame_width.saturating_sub(4) as usize,
        1,
    );
    if !line.spans.is_empty() {
        line.spans.insert(0, Span::raw(" "));
        line.spans.push(Span::raw(" "));
    }
    let _ = theme;
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(line: &Line) -> String {
        line.spans.iter().map(|s| s.content.as_ref()).collect()
    }

    fn items(words: &[&str]) -> Vec<Item> {
        words
            .iter()
            .map(|w| vec![Span::raw(w.to_string())])
            .collect()
    }

    #[test]
    fn items_that_do_not_fit_are_dropped_whole() {
        let line = fit(
            items(&["←/→ scrub", "space play", "Enter run again", "c cancel"]),
            Span::raw("  "),
            34,
            0,
        );
        assert_eq!(text(&line), "←/→ scrub  space play");
    }

    #[test]
    fn a_kept_first_item_is_cut_at_a_word() {
        let line = fit(
            items(&["rail at t = 0.4996 s: −u, mm against x, m"]),
            Span::raw(" "),
            30,
            1,
        );
        assert_eq!(text(&line), "rail at t = 0.4996 s: −u, mm…");
        assert_eq!(clip("short", 10), "short");
    }

    #[test]
    fn wrapping_keeps_words_whole_and_every_character() {
        let message = "time steps: about 1.272e9 (window 1.000e0 s, step 1.000e-9 s) exceeds the limit of 2000000";
        let lines = wrap(vec![Span::raw(message.to_string())], 30);
        assert!(lines.iter().all(|l| width(text(l).trim_end()) <= 30));
        let joined: String = lines.iter().map(text).collect();
        assert_eq!(joined, message);
        for l in &lines {
            let t = text(l);
            // No line ends inside a word of the message.
            assert!(message.contains(t.trim_end()), "{t:?}");
        }
    }
}
