//! The plain-text notation of the figures' labels, set as a reader expects it: callers write
//! `T^nf_2i`, `eps`, `Re lambda_i`, `1e-10`, and the figure shows T with a stacked
//! superscript "nf" and subscript "2i", ε, Re λ with subscript i, 10 with superscript −10.
//!
//! The rules, applied left to right:
//! * a whole word that names a Greek letter (`eps`, `mu`, `lambda`, `Delta`, ...: see
//!   [`greek`]) is the letter; digits right after it are its subscript (`nu1` is ν₁);
//! * `^` and `_` after a one-letter word, a Greek letter or another script start a
//!   superscript or subscript: `{...}` or a run of letters and digits (`T^nf_2i`, `P_e`,
//!   `x_{ij}`); a superscript and a subscript in a row are stacked. After a longer word
//!   (`file_name`) they are plain characters;
//! * a number with an exponent (`1.5e4`, `4.0e-6`, `1e-10`) is `1.5×10⁴`, `4.0×10⁻⁶`, `10⁻¹⁰`;
//! * a `-` before a number or between spaces is the minus sign −; `sqrt ` before a word is √.
//!
//! Texts without any of these are one plain run, written to the SVG as they are.

/// Where a run sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    Base,
    Sup,
    Sub,
}

/// A piece of text set in one place.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Run {
    pub place: Place,
    pub text: String,
    /// A subscript stacked under the superscript before it (or the other way round): it
    /// starts where that one started.
    pub stacked: bool,
}

/// Script size, as a fraction of the text's size.
pub const SCRIPT: f64 = 0.7;
/// Baseline shifts of superscripts (up) and subscripts (down), in the text's size.
pub const SUP_RISE: f64 = 0.38;
pub const SUB_DROP: f64 = 0.22;

/// The Greek letters by name; `eps` is ε too.
pub fn greek(word: &str) -> Option<char> {
    Some(match word {
        "alpha" => 'α',
        "beta" => 'β',
        "gamma" => 'γ',
        "Gamma" => 'Γ',
        "delta" => 'δ',
        "Delta" => 'Δ',
        "eps" | "epsilon" => 'ε',
        "zeta" => 'ζ',
        "eta" => 'η',
        "theta" => 'θ',
        "Theta" => 'Θ',
        "kappa" => 'κ',
        "lambda" => 'λ',
        "Lambda" => 'Λ',
        "mu" => 'μ',
        "nu" => 'ν',
        "xi" => 'ξ',
        "pi" => 'π',
        "Pi" => 'Π',
        "rho" => 'ρ',
        "sigma" => 'σ',
        "Sigma" => 'Σ',
        "tau" => 'τ',
        "phi" => 'φ',
        "Phi" => 'Φ',
        "chi" => 'χ',
        "psi" => 'ψ',
        "Psi" => 'Ψ',
        "omega" => 'ω',
        "Omega" => 'Ω',
        _ => return None,
    })
}

struct Out {
    runs: Vec<Run>,
    /// The last base text pushed may carry a script.
    base_ok: bool,
}

impl Out {
    fn push(&mut self, place: Place, s: &str, stacked: bool) {
        self.push_as(place, s, stacked, false);
    }
    /// `base_ok`: this base text may carry a script.
    fn push_as(&mut self, place: Place, s: &str, stacked: bool, base_ok: bool) {
        if s.is_empty() {
            return;
        }
        self.base_ok = base_ok;
        match self.runs.last_mut() {
            Some(r) if r.place == place && !stacked && place == Place::Base => r.text.push_str(s),
            _ => self.runs.push(Run {
                place,
                text: s.into(),
                stacked,
            }),
        }
    }
    /// What a `^` or `_` may follow: a one-letter word, a Greek letter, `sqrt` with its
    /// digits, a script.
    fn scriptable(&self) -> bool {
        self.base_ok || self.runs.last().is_some_and(|r| r.place != Place::Base)
    }
}

/// A number with an exponent at the start of `s`: (length, mantissa, exponent).
fn sci(s: &[char]) -> Option<(usize, String, String)> {
    let mut i = 0;
    while i < s.len() && (s[i].is_ascii_digit() || s[i] == '.') {
        i += 1;
    }
    let mant: String = s[..i].iter().collect();
    if !mant.chars().any(|c| c.is_ascii_digit()) || mant.matches('.').count() > 1 {
        return None;
    }
    if i >= s.len() || !(s[i] == 'e' || s[i] == 'E') {
        return None;
    }
    let mut j = i + 1;
    let neg = match s.get(j) {
        Some('-') => {
            j += 1;
            true
        }
        Some('+') => {
            j += 1;
            false
        }
        _ => false,
    };
    let d0 = j;
    while j < s.len() && s[j].is_ascii_digit() {
        j += 1;
    }
    if j == d0 || s.get(j).is_some_and(|c| c.is_alphanumeric()) {
        return None;
    }
    let digits: String = s[d0..j].iter().collect();
    let digits = digits.trim_start_matches('0');
    let digits = if digits.is_empty() { "0" } else { digits };
    let exp = if neg && digits != "0" {
        format!("−{digits}")
    } else {
        digits.to_string()
    };
    Some((j, mant, exp))
}

/// The runs of a label.
pub fn parse(s: &str) -> Vec<Run> {
    let cs: Vec<char> = s.chars().collect();
    let mut out = Out {
        runs: Vec::new(),
        base_ok: false,
    };
    let mut i = 0;
    // the place of the last script, for stacking a ^ after a _ (or a _ after a ^)
    let mut last_script: Option<Place> = None;
    while i < cs.len() {
        let c = cs[i];
        let prev_alnum = i > 0 && cs[i - 1].is_alphanumeric();
        if c.is_ascii_alphabetic() && !prev_alnum {
            let mut j = i;
            while j < cs.len() && cs[j].is_ascii_alphabetic() {
                j += 1;
            }
            let word: String = cs[i..j].iter().collect();
            if let Some(g) = greek(&word) {
                out.push_as(Place::Base, &g.to_string(), false, true);
                last_script = None;
                let mut k = j;
                while k < cs.len() && cs[k].is_ascii_digit() {
                    k += 1;
                }
                if k > j && !cs.get(k).is_some_and(|c| c.is_alphabetic()) {
                    let d: String = cs[j..k].iter().collect();
                    out.push(Place::Sub, &d, false);
                    last_script = Some(Place::Sub);
                    i = k;
                    continue;
                }
                // "Delta H" is ΔH
                if word == "Delta"
                    && cs.get(j) == Some(&' ')
                    && cs.get(j + 1).is_some_and(|c| c.is_ascii_uppercase())
                    && !cs.get(j + 2).is_some_and(|c| c.is_alphanumeric())
                {
                    j += 1;
                }
                i = j;
                continue;
            }
            if word == "sqrt"
                && cs.get(j) == Some(&' ')
                && cs.get(j + 1).is_some_and(|c| c.is_alphanumeric())
            {
                out.push(Place::Base, "√", false);
                last_script = None;
                i = j + 1;
                continue;
            }
            // sqrt2 is √2 (and may carry a script: sqrt2^3)
            let mut k = j;
            while word == "sqrt" && k < cs.len() && cs[k].is_ascii_digit() {
                k += 1;
            }
            if k > j && !cs.get(k).is_some_and(|c| c.is_alphanumeric()) {
                let d: String = cs[j..k].iter().collect();
                out.push_as(Place::Base, &format!("√{d}"), false, true);
                last_script = None;
                i = k;
                continue;
            }
            out.push_as(Place::Base, &word, false, word.len() == 1);
            last_script = None;
            i = j;
            continue;
        }
        if (c == '^' || c == '_') && out.scriptable() {
            let place = if c == '^' { Place::Sup } else { Place::Sub };
            let (body, next) = if cs.get(i + 1) == Some(&'{') {
                match cs[i + 2..].iter().position(|&c| c == '}') {
                    Some(k) => (cs[i + 2..i + 2 + k].iter().collect::<String>(), i + 3 + k),
                    None => (String::new(), i),
                }
            } else {
                let mut j = i + 1;
                while j < cs.len() && cs[j].is_ascii_alphanumeric() {
                    j += 1;
                }
                (cs[i + 1..j].iter().collect(), j)
            };
            if !body.is_empty() {
                // the script's own words: Greek letters and minus signs, no nested scripts
                let inner: String = parse(&body).into_iter().map(|r| r.text).collect();
                let stacked = matches!(last_script, Some(p) if p != place);
                out.push(place, &inner, stacked);
                last_script = if stacked { None } else { Some(place) };
                i = next;
                continue;
            }
        }
        if (c.is_ascii_digit() || c == '.') && !prev_alnum {
            if let Some((len, mant, exp)) = sci(&cs[i..]) {
                if mant != "1" {
                    out.push(Place::Base, &format!("{mant}×"), false);
                }
                out.push(Place::Base, "10", false);
                out.push(Place::Sup, &exp, false);
                last_script = Some(Place::Sup);
                i += len;
                continue;
            }
        }
        last_script = None;
        if c == '-' {
            let next_num = cs
                .get(i + 1)
                .is_some_and(|c| c.is_ascii_digit() || *c == '.');
            let before_ok = i == 0 || matches!(cs[i - 1], ' ' | '(' | '=' | '[' | ',');
            let spaced = i > 0 && cs[i - 1] == ' ' && cs.get(i + 1) == Some(&' ');
            if (next_num && before_ok) || spaced {
                out.push(Place::Base, "−", false);
                i += 1;
                continue;
            }
        }
        let mut b = [0u8; 4];
        out.push(Place::Base, c.encode_utf8(&mut b), false);
        i += 1;
    }
    out.runs
}

/// A run placed: its size, where it starts (x from the text's start) and its baseline
/// shift (down positive), in figure units.
#[derive(Clone, Debug, PartialEq)]
pub struct Placed<'a> {
    pub text: &'a str,
    pub size: f64,
    pub x: f64,
    pub shift: f64,
}

/// The runs placed at font size `size`, and the total advance.
pub fn place(runs: &[Run], size: f64) -> (Vec<Placed<'_>>, f64) {
    let mut out = Vec::new();
    let mut x = 0.0;
    // the start and width of the last script, for stacking
    let mut last: Option<(f64, f64)> = None;
    let mut end = 0.0f64;
    for r in runs {
        let s = match r.place {
            Place::Base => size,
            _ => size * SCRIPT,
        };
        let shift = match r.place {
            Place::Base => 0.0,
            Place::Sup => -SUP_RISE * size,
            Place::Sub => SUB_DROP * size,
        };
        let w = crate::font::width(&r.text, s);
        let start = match (r.stacked, last) {
            (true, Some((x0, _))) => x0,
            _ => end.max(x),
        };
        out.push(Placed {
            text: &r.text,
            size: s,
            x: start,
            shift,
        });
        x = start + w;
        end = end.max(x);
        last = (r.place != Place::Base).then_some((start, w));
    }
    (out, end)
}

/// The advance width of a label at font size `size`.
pub fn width(s: &str, size: f64) -> f64 {
    place(&parse(s), size).1
}

/// The label as it reads, without the places (for tests and messages).
pub fn plain(s: &str) -> String {
    parse(s).into_iter().map(|r| r.text).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn show(s: &str) -> String {
        parse(s)
            .into_iter()
            .map(|r| match r.place {
                Place::Base => r.text,
                Place::Sup => format!("^{{{}}}", r.text),
                Place::Sub if r.stacked => format!("_!{{{}}}", r.text),
                Place::Sub => format!("_{{{}}}", r.text),
            })
            .collect()
    }

    #[test]
    fn the_notation_is_set() {
        assert_eq!(show("|T^nf_2i - T| / T0"), "|T^{nf}_!{2i} − T| / T0");
        assert_eq!(show("eps (log scale)"), "ε (log scale)");
        assert_eq!(show("Re lambda_i"), "Re λ_{i}");
        assert_eq!(show("|omega_1|"), "|ω_{1}|");
        assert_eq!(
            show("P_e = 1.5 (gap), eps = .05"),
            "P_{e} = 1.5 (gap), ε = .05"
        );
        assert_eq!(show("nu1 = .0025"), "ν_{1} = .0025");
        assert_eq!(show("Delta H"), "ΔH");
        assert_eq!(show("sqrt C1"), "√C1");
        assert_eq!(show("k = sqrt2^10"), "k = √2^{10}");
        assert_eq!(show("1e-10"), "10^{−10}");
        assert_eq!(show("4.0e-6"), "4.0×10^{−6}");
        assert_eq!(show("1.5e4"), "1.5×10^{4}");
        assert_eq!(show("-5.0e-4"), "−5.0×10^{−4}");
        assert_eq!(show("x_{ij} and mu^{2}"), "x_{ij} and μ^{2}");
        assert_eq!(show("x_{theta}"), "x_{θ}");
    }

    #[test]
    fn words_and_names_stay_as_written() {
        for s in [
            "numeric-stabustab",
            "henon_heiles",
            "frequencies (toda)",
            "D4",
            "slope 8",
            "resonance",
            "1.2e6x",
            "mus",
            "a^",
            "x_{unclosed",
            "test <plot>",
            "",
        ] {
            assert_eq!(plain(s), s, "{s}");
        }
        assert_eq!(parse("D4").len(), 1);
    }

    /// Every string of up to 5 characters over the notation's alphabet: no panic, and the
    /// set text keeps every letter it was given but the exponents' e, in order.
    #[test]
    fn any_text_is_set_without_panicking() {
        let alpha: Vec<char> = "x^_{}1e-. TΔ".chars().collect();
        let mut strs = vec![String::new()];
        for _ in 0..5 {
            let next: Vec<String> = strs
                .iter()
                .flat_map(|s| alpha.iter().map(move |c| format!("{s}{c}")))
                .collect();
            for s in &next {
                let runs = parse(s);
                let (_, w) = place(&runs, 10.0);
                assert!(w.is_finite() && w >= 0.0, "{s:?}");
                let kept: String = runs
                    .iter()
                    .flat_map(|r| r.text.chars())
                    .filter(|c| c.is_ascii_alphabetic() && *c != 'e')
                    .collect();
                let given: String = s
                    .chars()
                    .filter(|c| c.is_ascii_alphabetic() && *c != 'e')
                    .collect();
                assert_eq!(kept, given, "{s:?}");
            }
            strs = next;
        }
    }

    #[test]
    fn stacked_scripts_take_the_wider_width() {
        let runs = parse("T^nf_2i");
        let (p, w) = place(&runs, 10.0);
        assert_eq!(p.len(), 3);
        assert_eq!(p[1].x, p[2].x, "stacked");
        assert!(p[1].shift < 0.0 && p[2].shift > 0.0);
        let t = crate::font::width("T", 10.0);
        let wide = crate::font::width("nf", 7.0).max(crate::font::width("2i", 7.0));
        assert!((w - (t + wide)).abs() < 1e-9, "{w}");
        // the text after a stack starts after the wider script
        let runs = parse("T^nf_2i x");
        let (p, _) = place(&runs, 10.0);
        assert!((p[3].x - (t + wide)).abs() < 1e-9);
    }
}
