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

/// A standalone document around `body`; every LaTeX output of kamnf goes through here, so
/// that one preamble compiles them all.
pub fn latex_document(body: &str) -> String {
    format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath,amssymb}}\n\\usepackage[margin=2cm]{{geometry}}\n\\allowdisplaybreaks\n\\sloppy\n\\begin{{document}}\n{body}\n\\end{{document}}\n"
    )
}
