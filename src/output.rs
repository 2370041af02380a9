//! Output formats shared by every subcommand.

use clap::ValueEnum;
use kamnf_poly::Signed;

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
        kamnf_plot::ImageFormat::Png => f.try_png()?,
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

/// [`json`] for the convention of docs/json.md: a NaN or an infinity anywhere in `v` (which
/// serde_json would write as `null`, indistinguishable from "absent") is an error naming
/// where it is, and nothing is written.
pub fn json_out<T: serde::Serialize>(v: &T) -> Result<String, String> {
    v.serialize(finite::Walk::root()).map_err(|e| {
        format!(
            "the JSON output would hold a non-finite number (NaN or infinity) at {}: nothing is written",
            e.0
        )
    })?;
    Ok(json(v))
}

/// A floating value in JSON: a number with every digit its type carries (docs/json.md).
/// f64 is written as the shortest decimal that reads back to the same double; wider types
/// (double-double) as their decimal digits, which a JSON number may have any number of.
pub enum JsonFloat {
    F64(f64),
    /// The decimal digits, or `None` for a value that is not finite (refused by [`json_out`]).
    Digits(Option<String>),
}

impl JsonFloat {
    /// `x` with every digit of its type: an f64 as itself, a double-double as
    /// `R::DIGITS` significant digits.
    pub fn of<R: kamnf_poly::Real>(x: R) -> JsonFloat {
        if R::DIGITS <= 17 {
            JsonFloat::F64(x.to_f64())
        } else if x.is_finite() {
            JsonFloat::Digits(Some(kamnf_poly::real::to_sci(x, R::DIGITS)))
        } else {
            JsonFloat::Digits(None)
        }
    }
}

impl serde::Serialize for JsonFloat {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            JsonFloat::F64(x) => s.serialize_f64(*x),
            JsonFloat::Digits(None) => s.serialize_f64(f64::NAN),
            JsonFloat::Digits(Some(d)) => {
                // a number in JSON's grammar (to_sci writes d.ddd...e-k), written verbatim
                let raw = serde_json::value::RawValue::from_string(d.clone())
                    .ok()
                    .filter(|r| r.get().parse::<f64>().is_ok())
                    .ok_or_else(|| serde::ser::Error::custom(format!("not a number: {d}")))?;
                raw.serialize(s)
            }
        }
    }
}

/// A serializer that writes nothing and fails at the first float that is not finite,
/// naming its path (`rows[2].energy`).
mod finite {
    use serde::ser::{self, Serialize};

    #[derive(Debug)]
    pub struct NotFinite(pub String);

    impl std::fmt::Display for NotFinite {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str(&self.0)
        }
    }

    impl std::error::Error for NotFinite {}

    impl ser::Error for NotFinite {
        fn custom<T: std::fmt::Display>(msg: T) -> Self {
            NotFinite(msg.to_string())
        }
    }

    /// Where the walk is: the path so far, and (in a list or map) the next element's name.
    pub struct Walk {
        path: String,
        index: usize,
        key: Option<String>,
    }

    impl Walk {
        pub fn root() -> Walk {
            Walk::at(String::new())
        }

        fn at(path: String) -> Walk {
            Walk {
                path,
                index: 0,
                key: None,
            }
        }

        fn field(&self, name: &str) -> Walk {
            if self.path.is_empty() {
                Walk::at(name.to_string())
            } else {
                Walk::at(format!("{}.{name}", self.path))
            }
        }

        fn element(&mut self) -> Walk {
            self.index += 1;
            Walk::at(format!("{}[{}]", self.path, self.index - 1))
        }

        fn float(self, x: f64) -> Result<(), NotFinite> {
            if x.is_finite() {
                Ok(())
            } else if self.path.is_empty() {
                Err(NotFinite("the top level".into()))
            } else {
                Err(NotFinite(self.path))
            }
        }
    }

    type R = Result<(), NotFinite>;

    impl ser::Serializer for Walk {
        type Ok = ();
        type Error = NotFinite;
        type SerializeSeq = Walk;
        type SerializeTuple = Walk;
        type SerializeTupleStruct = Walk;
        type SerializeTupleVariant = Walk;
        type SerializeMap = Walk;
        type SerializeStruct = Walk;
        type SerializeStructVariant = Walk;

        fn serialize_bool(self, _: bool) -> R {
            Ok(())
        }
        fn serialize_i8(self, _: i8) -> R {
            Ok(())
        }
        fn serialize_i16(self, _: i16) -> R {
            Ok(())
        }
        fn serialize_i32(self, _: i32) -> R {
            Ok(())
        }
        fn serialize_i64(self, _: i64) -> R {
            Ok(())
        }
        fn serialize_u8(self, _: u8) -> R {
            Ok(())
        }
        fn serialize_u16(self, _: u16) -> R {
            Ok(())
        }
        fn serialize_u32(self, _: u32) -> R {
            Ok(())
        }
        fn serialize_u64(self, _: u64) -> R {
            Ok(())
        }
        fn serialize_f32(self, x: f32) -> R {
            self.float(x as f64)
        }
        fn serialize_f64(self, x: f64) -> R {
            self.float(x)
        }
        fn serialize_char(self, _: char) -> R {
            Ok(())
        }
        fn serialize_str(self, _: &str) -> R {
            Ok(())
        }
        fn serialize_bytes(self, _: &[u8]) -> R {
            Ok(())
        }
        fn serialize_none(self) -> R {
            Ok(())
        }
        fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> R {
            v.serialize(self)
        }
        fn serialize_unit(self) -> R {
            Ok(())
        }
        fn serialize_unit_struct(self, _: &'static str) -> R {
            Ok(())
        }
        fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> R {
            Ok(())
        }
        fn serialize_newtype_struct<T: ?Sized + Serialize>(self, _: &'static str, v: &T) -> R {
            v.serialize(self)
        }
        fn serialize_newtype_variant<T: ?Sized + Serialize>(
            self,
            _: &'static str,
            _: u32,
            variant: &'static str,
            v: &T,
        ) -> R {
            v.serialize(self.field(variant))
        }
        fn serialize_seq(self, _: Option<usize>) -> Result<Walk, NotFinite> {
            Ok(self)
        }
        fn serialize_tuple(self, _: usize) -> Result<Walk, NotFinite> {
            Ok(self)
        }
        fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Walk, NotFinite> {
            Ok(self)
        }
        fn serialize_tuple_variant(
            self,
            _: &'static str,
            _: u32,
            variant: &'static str,
            _: usize,
        ) -> Result<Walk, NotFinite> {
            Ok(self.field(variant))
        }
        fn serialize_map(self, _: Option<usize>) -> Result<Walk, NotFinite> {
            Ok(self)
        }
        fn serialize_struct(self, _: &'static str, _: usize) -> Result<Walk, NotFinite> {
            Ok(self)
        }
        fn serialize_struct_variant(
            self,
            _: &'static str,
            _: u32,
            variant: &'static str,
            _: usize,
        ) -> Result<Walk, NotFinite> {
            Ok(self.field(variant))
        }
    }

    macro_rules! elements {
        ($($t:ident :: $f:ident),*) => {$(
            impl ser::$t for Walk {
                type Ok = ();
                type Error = NotFinite;
                fn $f<T: ?Sized + Serialize>(&mut self, v: &T) -> R {
                    let at = self.element();
                    v.serialize(at)
                }
                fn end(self) -> R {
                    Ok(())
                }
            }
        )*};
    }
    elements!(
        SerializeSeq::serialize_element,
        SerializeTuple::serialize_element,
        SerializeTupleStruct::serialize_field,
        SerializeTupleVariant::serialize_field
    );

    macro_rules! fields {
        ($($t:ident),*) => {$(
            impl ser::$t for Walk {
                type Ok = ();
                type Error = NotFinite;
                fn serialize_field<T: ?Sized + Serialize>(&mut self, name: &'static str, v: &T) -> R {
                    v.serialize(self.field(name))
                }
                fn end(self) -> R {
                    Ok(())
                }
            }
        )*};
    }
    fields!(SerializeStruct, SerializeStructVariant);

    impl ser::SerializeMap for Walk {
        type Ok = ();
        type Error = NotFinite;
        fn serialize_key<T: ?Sized + Serialize>(&mut self, k: &T) -> R {
            self.key = Some(match serde_json::to_value(k) {
                Ok(serde_json::Value::String(s)) => s,
                Ok(other) => other.to_string(),
                Err(_) => "?".into(),
            });
            Ok(())
        }
        fn serialize_value<T: ?Sized + Serialize>(&mut self, v: &T) -> R {
            let name = self.key.take().unwrap_or_else(|| "?".into());
            v.serialize(self.field(&name))
        }
        fn end(self) -> R {
            Ok(())
        }
    }
}

/// Text for LaTeX's text mode: special characters escaped. `|` is `\textbar` (in the
/// default OT1 encoding the character prints as an em dash), and `*` is a centred dot only
/// as a product (between a name or number and a name, number or parenthesis): `gcd*` keeps
/// its asterisk.
pub fn tex_text(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    (0..chars.len()).map(|i| tex_char(&chars, i)).collect()
}

/// Like [`tex_text`], with a line break allowed after every operator and comma, for long
/// formulas quoted as text.
pub fn tex_breakable(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    let mut o = String::new();
    for (i, &ch) in chars.iter().enumerate() {
        o.push_str(&tex_char(&chars, i));
        if matches!(ch, '+' | '-' | '*' | ',' | '(' | '/') {
            o.push_str("\\allowbreak{}");
        }
    }
    o
}

/// `chars[i]` for text mode (its neighbours decide what a `*` is).
fn tex_char(chars: &[char], i: usize) -> String {
    let ch = chars[i];
    let operand =
        |c: Option<&char>, open: char| c.is_some_and(|&c| c.is_ascii_alphanumeric() || c == open);
    match ch {
        '\\' => "\\textbackslash{}".into(),
        '{' | '}' | '$' | '&' | '#' | '%' | '_' => format!("\\{ch}"),
        '^' => "\\textasciicircum{}".into(),
        '~' => "\\textasciitilde{}".into(),
        '<' => "\\textless{}".into(),
        '>' => "\\textgreater{}".into(),
        '|' => "\\textbar{}".into(),
        '*' if i > 0 && operand(chars.get(i - 1), ')') && operand(chars.get(i + 1), '(') => {
            "$\\cdot$".into()
        }
        _ => ch.to_string(),
    }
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

/// An expression as read (`Expr`: nothing expanded, combined or cancelled, so that a
/// misprint such as `1/2*(f1+f1)` stays as printed) in LaTeX math.
pub fn tex_expr(e: &kamnf_poly::expr::Expr) -> String {
    use kamnf_poly::expr::{Expr, Func};
    use kamnf_poly::mpoly::latex_name;
    use kamnf_poly::Show;
    // a factor or a base in parentheses unless it is a name, a call or a natural number
    fn atom(e: &Expr) -> String {
        match e {
            Expr::Name(_) | Expr::Pi | Expr::Call(..) => tex_expr(e),
            Expr::Num(r) if r.is_integer() && !r.is_negative() => tex_expr(e),
            _ => format!("({})", tex_expr(e)),
        }
    }
    /// Factors (rendered, and whether each is a number), side by side.
    fn product(fs: &[(String, bool)]) -> String {
        let mut o = String::new();
        for (i, (t, num)) in fs.iter().enumerate() {
            // two numbers side by side need a dot
            if i > 0 {
                o.push_str(if *num && fs[i - 1].1 { " \\cdot " } else { " " });
            }
            o.push_str(t);
        }
        o
    }
    /// `s` without parentheses around the whole of it (a fraction's bar groups it).
    fn bare(s: &str) -> &str {
        let Some(inner) = s.strip_prefix('(').and_then(|t| t.strip_suffix(')')) else {
            return s;
        };
        let mut depth = 0i32;
        for c in inner.chars() {
            depth += match c {
                '(' => 1,
                ')' => -1,
                _ => 0,
            };
            if depth < 0 {
                return s;
            }
        }
        inner
    }
    fn factor(f: &Expr) -> (String, bool) {
        let t = match f {
            Expr::Pow(..) => tex_expr(f),
            _ => atom(f),
        };
        let num = match f {
            Expr::Pow(b, _) => matches!(**b, Expr::Num(_)),
            _ => matches!(f, Expr::Num(_)),
        };
        (t, num)
    }
    match e {
        Expr::Num(r) => r.show(kamnf_poly::Style::Latex),
        Expr::Pi => "\\pi".into(),
        Expr::Name(n) => latex_name(n),
        Expr::Sum(ts) => {
            let mut o = String::new();
            for (i, (neg, t)) in ts.iter().enumerate() {
                let body = match &**t {
                    Expr::Sum(_) => format!("({})", tex_expr(t)),
                    _ => tex_expr(t),
                };
                o.push_str(match (i, neg) {
                    (0, false) => "",
                    (0, true) => "-",
                    (_, false) => " + ",
                    (_, true) => " - ",
                });
                o.push_str(&body);
            }
            o
        }
        Expr::Product(fs) => {
            // a number over a number (`1/2*x`) is a fraction of its own, as printed
            // a leading negative number is the sign of the product
            if let Some((false, n)) = fs.first() {
                let pos = match &**n {
                    Expr::Num(r) if r.is_negative() => {
                        Some(std::sync::Arc::new(Expr::Num(kamnf_poly::Ring::neg(r))))
                    }
                    Expr::Neg(x) => Some(x.clone()),
                    _ => None,
                };
                if let Some(p) = pos {
                    let mut fs = fs.clone();
                    fs[0].1 = p;
                    return format!("-{}", tex_expr(&Expr::Product(fs)));
                }
            }
            let mut up: Vec<(String, bool)> = Vec::new();
            let mut down: Vec<(String, bool)> = Vec::new();
            let mut i = 0;
            while i < fs.len() {
                match (&fs[i], fs.get(i + 1)) {
                    ((false, a), Some((true, b)))
                        if matches!(**a, Expr::Num(_)) && matches!(**b, Expr::Num(_)) =>
                    {
                        up.push((
                            format!("\\frac{{{}}}{{{}}}", tex_expr(a), tex_expr(b)),
                            true,
                        ));
                        i += 2;
                        continue;
                    }
                    ((false, a), _) => up.push(factor(a)),
                    ((true, b), _) => down.push(factor(b)),
                }
                i += 1;
            }
            if down.is_empty() {
                return product(&up);
            }
            // a fraction cannot be broken across lines: long factors stand after it, as
            // the paper writes its coefficients (`\frac{32 (f_1+f_2)^5}{(f_1-f_2)^2} (...)`)
            let (long, short): (Vec<_>, Vec<_>) = up.into_iter().partition(|f| f.0.len() > 40);
            let top = if short.is_empty() {
                "1".into()
            } else {
                product(&short)
            };
            let frac = format!("\\frac{{{}}}{{{}}}", bare(&top), bare(&product(&down)));
            if long.is_empty() {
                frac
            } else {
                format!("{frac} {}", product(&long))
            }
        }
        Expr::Neg(x) => match &**x {
            Expr::Sum(_) => format!("-({})", tex_expr(x)),
            _ => format!("-{}", tex_expr(x)),
        },
        Expr::Pow(b, k) => format!("{}^{{{}}}", atom(b), k.show(kamnf_poly::Style::Latex)),
        Expr::Call(f, x) => match f {
            Func::Sqrt => format!("\\sqrt{{{}}}", tex_expr(x)),
            _ => format!("\\{}({})", f.name(), tex_expr(x)),
        },
    }
}

/// A formula quoted from the paper or computed, as mathematics in running text: the
/// paper's own LaTeX source typeset, a number verbatim, an expression kamnf reads through
/// [`tex_expr`] with [`tex_break_points`]; anything else (prose with formulas) as
/// breakable typewriter text.
pub fn tex_quoted_formula(s: &str) -> String {
    let t = s.trim();
    let decimal = !t.is_empty()
        && t.trim_start_matches('-')
            .chars()
            .all(|c| c.is_ascii_digit() || c == '.');
    if decimal {
        return format!("${t}$");
    }
    // the paper's source: a control sequence or a braced sub- or superscript
    if t.contains('\\') || t.contains("_{") || t.contains("^{") {
        return format!("${t}$");
    }
    match kamnf_poly::expr::Expr::parse(t) {
        Ok(e) => format!("${}$", tex_break_points(&tex_expr(&e))),
        Err(_) => format!("\\texttt{{{}}}", tex_breakable(s)),
    }
}

/// Prose with ASCII formulas in it (the statements of claims: `D4 = H4(...) =
/// 128*(f1 + f2)^5*(...)`) for LaTeX: each piece between `, `, `: `, `; `, ` = ` and ` := `
/// (outside parentheses) that kamnf reads as an expression with a product or a power is
/// typeset as mathematics through [`tex_expr`]; the rest is text ([`tex_text`]).
pub fn tex_prose(s: &str) -> String {
    const SEPS: [&str; 5] = [" := ", " = ", ", ", ": ", "; "];
    let mut o = String::new();
    let mut depth = 0i32;
    let mut start = 0;
    let mut i = 0;
    let piece = |p: &str, o: &mut String| {
        let t = p.trim();
        let formula = t.contains('*') || t.contains('^');
        match kamnf_poly::expr::Expr::parse(t) {
            Ok(e) if formula => {
                o.push_str(&p[..p.len() - p.trim_start().len()]);
                o.push_str(&format!("${}$", tex_break_points(&tex_expr(&e))));
                o.push_str(&p[p.trim_end().len()..]);
            }
            _ => o.push_str(&tex_text(p)),
        }
    };
    while i < s.len() {
        let c = s.as_bytes()[i];
        depth += match c {
            b'(' => 1,
            b')' => -1,
            _ => 0,
        };
        if depth == 0 {
            if let Some(sep) = SEPS.iter().find(|sep| s[i..].starts_with(**sep)) {
                piece(&s[start..i], &mut o);
                o.push_str(&tex_text(sep));
                i += sep.len();
                start = i;
                continue;
            }
        }
        i += s[i..].chars().next().map_or(1, char::len_utf8);
    }
    piece(&s[start..], &mut o);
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

    /// A NaN or infinity is refused with its path; finite values and nulls pass, and
    /// double-double digits are written as a JSON number, verbatim.
    #[test]
    fn non_finite_numbers_are_refused_with_their_path() {
        #[derive(serde::Serialize)]
        struct Row {
            eps: f64,
            energy: Option<f64>,
        }
        #[derive(serde::Serialize)]
        struct Doc {
            rows: Vec<Row>,
            by_order: std::collections::BTreeMap<String, f64>,
        }
        let row = |e: f64| Row {
            eps: 1e-4,
            energy: Some(e),
        };
        let ok = Doc {
            rows: vec![
                row(1.0),
                Row {
                    eps: 2e-4,
                    energy: None,
                },
            ],
            by_order: [("4".to_string(), 3.9)].into(),
        };
        assert!(json_out(&ok).unwrap().contains("\"energy\": null"));
        let bad = Doc {
            rows: vec![row(1.0), row(f64::NAN)],
            by_order: Default::default(),
        };
        let e = json_out(&bad).unwrap_err();
        assert!(e.contains("at rows[1].energy:"), "{e}");
        let bad = Doc {
            rows: vec![],
            by_order: [("6".to_string(), f64::INFINITY)].into(),
        };
        assert!(json_out(&bad).unwrap_err().contains("at by_order.6:"));
        assert!(json_out(&JsonFloat::Digits(None)).is_err());
        let d = <kamnf_poly::DD as kamnf_poly::Real>::from_f64(0.1);
        let s = json_out(&vec![JsonFloat::of(d), JsonFloat::of(0.1f64)]).unwrap();
        assert_eq!(s, "[\n  1.0000000000000000555111512312578e-1,\n  0.1\n]\n");
    }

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

    /// Quoted formulas keep their printed form, typeset as mathematics.
    #[test]
    fn quoted_formulas_are_mathematics_as_printed() {
        assert_eq!(
            tex_quoted_formula("1/2*(f1+f1)"),
            "$\\frac{1}{2} (f_{1} + f_{1})$"
        );
        assert_eq!(
            tex_quoted_formula("-64*(f1+f2)^7/(f1-f2)^4"),
            "$-\\frac{64 (f_{1} + f_{2})^{7}}{(f_{1} - f_{2})^{4}}$"
        );
        assert_eq!(tex_quoted_formula(".9995410553688"), "$.9995410553688$");
        assert_eq!(tex_quoted_formula("A_{20}w_1^2"), "$A_{20}w_1^2$");
        assert_eq!(
            tex_quoted_formula("a |b|"),
            "\\texttt{a \\textbar{}b\\textbar{}}"
        );
    }

    /// The formulas in a claim are mathematics, its words text.
    #[test]
    fn formulas_in_prose() {
        assert_eq!(
            tex_prose("D4 = H4(w1 = omega2, w2 = omega1) = 128*(f1 + f2)^5*f2"),
            "D4 = H4(w1 = omega2, w2 = omega1) = $128 (f_{1} + f_{2})^{5} f_{2}$"
        );
        assert_eq!(
            tex_prose("so D4(t*f1) = t^11*D4; for f2 > 0"),
            "so D4(t$\\cdot$f1) = $t^{11} D_{4}$; for f2 \\textgreater{} 0"
        );
    }

    /// Issue 14 item 11: `|` is not an em dash, and only a product's `*` is a dot.
    #[test]
    fn bars_and_asterisks_in_text() {
        assert_eq!(tex_text("log2 |x|"), "log2 \\textbar{}x\\textbar{}");
        assert_eq!(tex_text("printed.gcd* holds"), "printed.gcd* holds");
        assert_eq!(
            tex_text("128*(f1 + f2)*mu"),
            "128$\\cdot$(f1 + f2)$\\cdot$mu"
        );
        assert_eq!(
            tex_breakable("gcd*, 2*x"),
            "gcd*\\allowbreak{},\\allowbreak{} 2$\\cdot$\\allowbreak{}x"
        );
    }
}
