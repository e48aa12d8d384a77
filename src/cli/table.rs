//! Plain-text tables with aligned columns, for `--format text`.

/// Render rows under a header, each column padded to its widest cell: the
/// first `left` columns left-aligned (text), the rest right-aligned (numbers).
pub fn render(header: &[&str], rows: &[Vec<String>]) -> String {
    render_aligned(header, rows, 1)
}

/// [`render`] with the first `left` columns left-aligned.
pub fn render_aligned(header: &[&str], rows: &[Vec<String>], left: usize) -> String {
    let mut widths: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (w, c) in widths.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |cells: Vec<&str>| {
        cells
            .iter()
            .zip(&widths)
            .enumerate()
            .map(|(i, (c, w))| {
                let pad = w.saturating_sub(c.chars().count());
                if i < left {
                    format!("{c}{}", " ".repeat(pad))
                } else {
                    format!("{}{c}", " ".repeat(pad))
                }
            })
            .collect::<Vec<_>>()
            .join("  ")
            .trim_end()
            .to_string()
    };
    let mut out = line(header.to_vec());
    out.push('\n');
    for r in rows {
        out.push_str(&line(r.iter().map(String::as_str).collect()));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn columns_align() {
        let t = super::render(&["a", "bb"], &[vec!["xyz".into(), "1".into()]]);
        // widths 3 and 2, two spaces between columns, numbers right-aligned
        assert_eq!(t, "a    bb\nxyz   1\n");
    }
}
