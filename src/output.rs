//! Output formats shared by every subcommand.

use clap::ValueEnum;

/// `--format`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum Format {
    #[default]
    Text,
    Latex,
    Json,
}

/// `--format` of the commands that have no LaTeX form (stability, simulate): `--help` offers
/// only what works.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum DataFormat {
    #[default]
    Text,
    Json,
}

/// Writes `text` to stdout. A reader that has gone away (`kamnf ... | head`) is not an
/// error: `print!` would panic there.
pub fn emit(text: &str) -> std::io::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r,
    }
}

/// Set when a file could not be written, so that `main` exits with 1 (a failed write, like a
/// failed check) rather than 2 (bad input), though commands carry errors as messages.
static WRITE_FAILED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Whether [`write_file`] failed in this process.
pub fn write_failed() -> bool {
    WRITE_FAILED.load(std::sync::atomic::Ordering::Relaxed)
}

/// Writes `bytes` to `path` through a temporary file in the same folder that is renamed over
/// `path` once complete: a full disk or a killed process never leaves half a file. A failure
/// is one line naming the file.
pub fn write_file(path: &std::path::Path, bytes: &[u8]) -> Result<(), String> {
    use std::io::Write;
    let fail = |e: &dyn std::fmt::Display| {
        WRITE_FAILED.store(true, std::sync::atomic::Ordering::Relaxed);
        format!("cannot write {}: {e}", path.display())
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => std::path::Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".kamnf-")
        .tempfile_in(dir)
        .map_err(|e| fail(&e))?;
    tmp.write_all(bytes)
        .and_then(|()| tmp.flush())
        .and_then(|()| tmp.as_file().sync_all())
        .map_err(|e| fail(&e))?;
    tmp.persist(path).map_err(|e| fail(&e.error))?;
    Ok(())
}

/// Writes a figure as SVG or PNG, by the extension of `path`, through [`write_file`].
pub fn save_figure(f: &kamnf_plot::Figure, path: &std::path::Path) -> Result<(), String> {
    let bytes = match kamnf_plot::ImageFormat::of(path)? {
        kamnf_plot::ImageFormat::Svg => f.svg().into_bytes(),
        kamnf_plot::ImageFormat::Png => f.png(),
    };
    write_file(path, &bytes)
}

/// Writes `dir/stem.svg` and `dir/stem.png` (creating `dir`); the paths written.
pub fn save_figure_both(
    f: &kamnf_plot::Figure,
    dir: &std::path::Path,
    stem: &str,
) -> Result<Vec<String>, String> {
    std::fs::create_dir_all(dir).map_err(|e| {
        WRITE_FAILED.store(true, std::sync::atomic::Ordering::Relaxed);
        format!("cannot create {}: {e}", dir.display())
    })?;
    let mut out = Vec::new();
    for ext in ["svg", "png"] {
        let p = dir.join(format!("{stem}.{ext}"));
        save_figure(f, &p)?;
        out.push(p.display().to_string());
    }
    Ok(out)
}

/// A float for people: `{x}` where that is short, scientific notation (`1e308`, `1.5e-300`)
/// for the very large and very small, so that no message or table prints 300 digits.
pub fn num(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() || (1e-5..1e15).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// `{x:.prec$}` where that is short, `{x:.prec$e}` for the very large and very small: the
/// fixed-point columns of stability and simulate, unchanged for values near 1.
pub fn fixed(x: f64, prec: usize) -> String {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() || (1e-4..1e12).contains(&a) {
        format!("{x:.prec$}")
    } else {
        format!("{x:.prec$e}")
    }
}

/// Pretty JSON with a trailing newline; serialization of our own types cannot fail.
pub fn json<T: serde::Serialize>(v: &T) -> String {
    let mut s = serde_json::to_string_pretty(v).expect("serializable");
    s.push('\n');
    s
}

/// Text for LaTeX's text mode: special characters escaped.
pub fn tex_text(s: &str) -> String {
    let mut o = String::new();
    for ch in s.chars() {
        match ch {
            '\\' => o.push_str("\\textbackslash{}"),
            '{' | '}' | '$' | '&' | '#' | '%' | '_' => {
                o.push('\\');
                o.push(ch);
            }
            '^' => o.push_str("\\textasciicircum{}"),
            '~' => o.push_str("\\textasciitilde{}"),
            '<' => o.push_str("\\textless{}"),
            '>' => o.push_str("\\textgreater{}"),
            '*' => o.push_str("$\\cdot$"),
            _ => o.push(ch),
        }
    }
    o
}

/// Like [`tex_text`], with a line break allowed after every operator and comma, for long
/// formulas quoted as text.
pub fn tex_breakable(s: &str) -> String {
    let mut o = String::new();
    for ch in s.chars() {
        o.push_str(&tex_text(&ch.to_string()));
        if matches!(ch, '+' | '-' | '*' | ',' | '(' | '/') {
            o.push_str("\\allowbreak{}");
        }
    }
    o
}

/// A long formula that never runs off the page: display-style math in ragged-right
/// paragraphs where TeX may break a line only where [`tex_break_points`] allows it (between
/// terms, never inside a number, a fraction or a short factor), instead of rows of an
/// `align*` that are as wide as they happen to be. The first paragraph starts at the
/// margin, later ones 2em in (one term of a sum each, as the paper sets them); every
/// continuation line is 4em in. Base LaTeX only: no breqn.
pub fn tex_flow(paras: &[String]) -> String {
    let mut o =
        String::from("\\par\\medskip\n{\\raggedright\\binoppenalty=10000 \\relpenalty=10000\n");
    for (i, p) in paras.iter().enumerate() {
        let lead = if i == 0 { "" } else { "\\hspace*{2em}" };
        o.push_str(&format!(
            "\\noindent\\hangindent=4em\\hangafter=1 {lead}$\\displaystyle {p}$\\par\n"
        ));
    }
    o.push_str("}\\medskip\n");
    o
}

/// `s` (a math fragment, `\n` between its lines) with break points for [`tex_flow`]: before
/// ` + ` and ` - ` outside braces, free at the top level and discouraged (penalty 200 a
/// level) inside parentheses longer than a short factor like `(f_{1} + f_{2})`, which stays
/// whole; a `\n` at the top level forces a break, one inside parentheses is a space.
pub fn tex_break_points(s: &str) -> String {
    /// A parenthesised group shorter than this (in LaTeX source) is never broken.
    const SHORT: usize = 40;
    let b = s.as_bytes();
    // the length of the group each '(' opens (unmatched: to the end)
    let mut len = vec![0usize; b.len()];
    let mut open = Vec::new();
    for (i, &c) in b.iter().enumerate() {
        match c {
            b'(' => open.push(i),
            b')' => {
                if let Some(j) = open.pop() {
                    len[j] = i - j;
                }
            }
            _ => {}
        }
    }
    for j in open {
        len[j] = b.len() - j;
    }
    let mut o = String::with_capacity(s.len() + s.len() / 4);
    // the enclosing groups: whether each may be broken
    let mut groups: Vec<bool> = Vec::new();
    let mut braces = 0usize;
    for (i, ch) in s.char_indices() {
        match ch {
            '{' => braces += 1,
            '}' => braces = braces.saturating_sub(1),
            '(' => groups.push(len[i] >= SHORT),
            ')' => {
                groups.pop();
            }
            _ => {}
        }
        let forced = ch == '\n' && groups.is_empty() && braces == 0;
        if forced {
            o.push_str(" \\penalty-10000");
        }
        let ch = if ch == '\n' { ' ' } else { ch };
        let top = braces == 0 && groups.iter().all(|&g| g);
        if !forced && top && ch == ' ' && matches!(b.get(i + 1..i + 3), Some(b"+ " | b"- ")) {
            if groups.is_empty() {
                o.push_str(" \\allowbreak");
            } else {
                o.push_str(&format!(" \\penalty{}", 200 * groups.len()));
            }
        }
        o.push(ch);
    }
    o
}

/// A standalone document around `body`; every LaTeX output of kamnf goes through here, so
/// that one preamble compiles them all.
pub fn latex_document(body: &str) -> String {
    format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath,amssymb}}\n\\usepackage[margin=2cm]{{geometry}}\n\\allowdisplaybreaks\n\\sloppy\n\\begin{{document}}\n{body}\n\\end{{document}}\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Breaks go between terms only: not inside a number or a fraction, not inside a short
    /// factor; a top-level line end is a forced break, one inside parentheses a space.
    #[test]
    fn break_points_fall_between_terms() {
        assert_eq!(
            tex_break_points("\\frac{12 + 3}{4} w_{1} - 1234567 w_{2}"),
            "\\frac{12 + 3}{4} w_{1} \\allowbreak - 1234567 w_{2}"
        );
        assert_eq!(
            tex_break_points("(f_{1} + f_{2}) \\mu\n+ 8 f_{1}"),
            "(f_{1} + f_{2}) \\mu \\penalty-10000 + 8 f_{1}"
        );
        let long = "2 (11 f_{1}^{2} + 36 f_{1} f_{2} + f_{2}^{2}\n+ 7 f_{2}^{3}) \\mu";
        assert_eq!(
            tex_break_points(long),
            "2 (11 f_{1}^{2} \\penalty200 + 36 f_{1} f_{2} \\penalty200 + f_{2}^{2} \\penalty200 + 7 f_{2}^{3}) \\mu"
        );
    }
}
