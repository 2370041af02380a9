//! The command-line defects of issue 14 (items 1, 3, 4, 5, 6, 7, 10, 14 and the top-level
//! `kamnf --format json`), each kept fixed by a test.

mod common;
use common::{assert_one_line_error, kamnf};
use std::io::Read;
use std::process::{Command, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_kamnf"))
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("kamnf-issue14-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// No number with 20 or more digits in a row (a 300-digit fixed-point float).
fn no_long_numbers(s: &str) {
    let mut run = 0;
    for c in s.chars() {
        run = if c.is_ascii_digit() { run + 1 } else { 0 };
        assert!(run < 20, "a long number in: {s}");
    }
}

// ---- item 1: closed pipes and write errors

#[test]
fn a_closed_pipe_ends_quietly() {
    // 111 KB of text: more than a pipe holds
    let mut child = bin()
        .args(["normal-form", "--order", "10"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut out = child.stdout.take().unwrap();
    let mut first = [0u8; 16];
    out.read_exact(&mut first).unwrap();
    drop(out);
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    assert_eq!(&first, b"Normal form of e");
    assert_eq!(status.code(), Some(0), "{err}");
    assert_eq!(err, "");
}

#[test]
fn a_full_disk_is_one_line_and_exit_1() {
    for args in [
        &["errata"][..],
        &["report"],
        &["stability", "--sweep-Pe", "0:2.5:26"],
        &["normal-form", "--order", "3", "--format", "json"],
    ] {
        let out = bin()
            .args(args)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with("kamnf: cannot write the output: "), "{err}");
    }
}

#[test]
fn a_plot_that_cannot_be_written_is_one_line_and_exit_1() {
    let d = tmp("plotfail");
    let bad = d.join("missing-folder").join("r.svg");
    let (code, out, err) = kamnf(&[
        "stability",
        "--sweep-Pe",
        "0:2.5:6",
        "--plot",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{out}{err}");
    assert_eq!(out, "");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with(&format!("kamnf: cannot write {}: ", bad.display())),
        "{err}"
    );
    // a good one leaves the figure and no temporary file
    let good = d.join("r.svg");
    let (code, _, err) = kamnf(&[
        "stability",
        "--sweep-Pe",
        "0:2.5:6",
        "--plot",
        good.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let names: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, vec!["r.svg".to_string()]);
    assert!(std::fs::read_to_string(&good)
        .unwrap()
        .ends_with("</svg>\n"));
    std::fs::remove_dir_all(&d).ok();
}

// ---- item 3: overflow is an error naming the input; scientific notation

#[test]
fn overflowing_inputs_are_errors_naming_them() {
    let e = assert_one_line_error(&["stability", "--Pe", "1e308"]);
    assert!(e.contains("P_e = 1e308") && e.contains("F_q"), "{e}");
    let e = assert_one_line_error(&["stability", "--Pe", "1.5", "--Se", "1e308"]);
    assert!(e.contains("S_e = 1e308"), "{e}");
    let e = assert_one_line_error(&[
        "stability",
        "--I1",
        "3",
        "--I3",
        "1e308",
        "--l",
        "1.5",
        "--Se",
        "-1",
        "--Pe",
        "1e308",
        "--format",
        "json",
    ]);
    assert!(e.contains("P_e = 1e308"), "{e}");
    // the sweep stops at its first point out of range, 5e307
    let e = assert_one_line_error(&["stability", "--sweep-Pe", "0:1e308:3"]);
    assert!(e.contains("P_e = 5e307"), "{e}");
    let e = assert_one_line_error(&["stability", "--I1", "-1e300", "--Pe", "1"]);
    assert!(e.contains("I1 = -1e300"), "{e}");
    let e = assert_one_line_error(&["stability", "--m", "1e200", "--l", "1e200", "--Pe", "1"]);
    assert!(e.contains("m = 1e200, l = 1e200"), "{e}");
}

#[test]
fn large_and_small_floats_print_in_scientific_notation() {
    let (code, out, err) = kamnf(&["stability", "--M3", "1e-300", "--Se", "1e-9", "--Pe", "3"]);
    assert_eq!(code, 0, "{err}");
    no_long_numbers(&out);
    assert!(out.contains("F_q = -9.000000000000e300"), "{out}");
    assert!(out.contains("S_e = 1e-9"), "{out}");
    // values near 1 keep their fixed-point form
    let (_, out, _) = kamnf(&["stability", "--Pe", "1.5"]);
    assert!(
        out.contains("F_p = 0.333333333333, F_q = -1.250000000000"),
        "{out}"
    );
}

// ---- item 4: sizes that make a statement vacuous

#[test]
fn vacuous_sizes_are_refused() {
    for (flag, n) in [
        ("--spectrum-points", "0"),
        ("--spectrum-points", "3"),
        ("--transition-points", "0"),
        ("--transition-points", "1"),
        ("--spectrum-points", "100001"),
    ] {
        let e = assert_one_line_error(&["simulate", flag, n, "--fraction", "0.001"]);
        assert!(
            e.contains(&format!("{flag} {n}")) && e.contains("use 4..="),
            "{e}"
        );
    }
    let e = assert_one_line_error(&["simulate", "--samples", "1"]);
    assert!(e.contains("2..=1000000"), "{e}");
}

// ---- item 5: the zoom of Fig. numeric-transition shows the sign change

/// The y tick values of the panel titled `title`: the end-anchored labels just before it.
fn y_ticks(svg: &str, title: &str) -> Vec<f64> {
    let texts: Vec<(&str, &str)> = svg
        .lines()
        .filter_map(|l| {
            let l = l.strip_prefix("<text ")?;
            let (attrs, rest) = l.split_once('>')?;
            Some((attrs, rest.strip_suffix("</text>")?))
        })
        .collect();
    let i = texts
        .iter()
        .position(|t| t.1 == title)
        .unwrap_or_else(|| panic!("no panel {title}"));
    texts[..i]
        .iter()
        .rev()
        .take_while(|t| t.0.contains(r#"text-anchor="end""#))
        .map(|t| tick_value(t.1))
        .collect()
}

/// A tick label as kamnf-plot sets it back to a number: the tags of its sub- and
/// superscripts left out, 4×10⁻⁶ (`4×10<tspan ..>−6</tspan>`) read as 4e-6, 10⁻⁶ as 1e-6.
fn tick_value(svg_text: &str) -> f64 {
    let mut plain = String::new();
    let mut in_tag = false;
    for c in svg_text.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            _ if !in_tag => plain.push(c),
            _ => {}
        }
    }
    let plain = plain.replace('−', "-");
    let s = match plain.split_once("×10") {
        Some((m, e)) => format!("{m}e{e}"),
        None if plain.starts_with("10") && svg_text.contains("<tspan") => {
            format!("1e{}", &plain[2..])
        }
        None => plain,
    };
    s.parse()
        .unwrap_or_else(|_| panic!("tick label {svg_text:?} is not a number"))
}

#[test]
fn the_transition_zoom_spans_the_sign_change_with_one_colour() {
    let d = tmp("zoom");
    let (code, out, err) = kamnf(&[
        "simulate",
        "--figure",
        "transition",
        "--fraction",
        "0.0005",
        "--transition-points",
        "4",
        "--format",
        "json",
        "--out-dir",
        d.to_str().unwrap(),
    ]);
    assert!(code == 0 || code == 1, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    // the positive real parts in the gap, from the data
    let gap_max = v["spectrum"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["eps"] == 0.05 && p["p_e"].as_f64().unwrap() > 1.02)
        .filter(|p| p["p_e"].as_f64().unwrap() < 1.98)
        .flat_map(|p| p["eigenvalues"].as_array().unwrap().clone())
        .map(|z| z["re"].as_f64().unwrap())
        .fold(0.0, f64::max);
    assert!(gap_max > 1e-6 && gap_max < 1e-5, "{gap_max}");
    let svg = std::fs::read_to_string(d.join("numeric-transition.svg")).unwrap();
    // the title as set: eps is ε
    let t = y_ticks(&svg, "zoom of the real parts, ε = 0.05");
    let (lo, hi) = t
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    // the paper's -2e-6 ... 5e-6: below zero, above the largest positive real part's
    // order, and no wider than 1e-5
    assert!((-1e-5..0.0).contains(&lo), "{t:?}");
    assert!(hi >= 0.5 * gap_max && hi <= 1e-5, "{t:?}");
    assert_eq!(t, vec![4e-6, 2e-6, 0.0, -2e-6]);
    // the dots (the real parts) are one colour, named by one legend entry
    let fills: std::collections::BTreeSet<&str> = svg
        .lines()
        .filter(|l| l.starts_with("<circle"))
        .filter_map(|l| l.split("fill=\"").nth(1)?.split('"').next())
        .collect();
    assert_eq!(fills.len(), 1, "{fills:?}");
    std::fs::remove_dir_all(&d).ok();
}

// ---- item 6: progress on a terminal only

#[test]
fn no_progress_when_stderr_is_not_a_terminal() {
    for args in [
        &["normal-form", "--order", "9"][..],
        &["periods", "--orders", "4,6,8,10"],
        &["simulate", "--Pe", "1.5", "--periods", "200"],
    ] {
        let (code, _, err) = kamnf(args);
        assert_eq!(code, 0, "{args:?}");
        assert_eq!(err, "", "{args:?}");
    }
}

/// Runs `kamnf args` under `script`, on a pseudo-terminal; None where `script` is missing.
fn on_a_terminal(args: &str) -> Option<String> {
    let cmd = format!("{} {args} > /dev/null", env!("CARGO_BIN_EXE_kamnf"));
    let out = Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .stdin(Stdio::null())
        .output()
        .ok()?;
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}

#[test]
fn a_bar_with_the_current_order_on_a_terminal() {
    let Some(tty) = on_a_terminal("normal-form --order 10") else {
        eprintln!("no `script` here: the terminal test is skipped");
        return;
    };
    assert!(tty.contains("kamnf normal-form"), "{tty:?}");
    assert!(tty.contains("of H20"), "{tty:?}");
    assert!(
        tty.contains("H12 of H20") || tty.contains("H20 of H20"),
        "{tty:?}"
    );
    let tty = on_a_terminal("periods --orders 4,20").unwrap();
    assert!(tty.contains("kamnf periods"), "{tty:?}");
}

// ---- item 7: r at the precision's floor

#[test]
fn noise_in_r_is_marked_with_a_hint() {
    let args = [
        "periods", "--f1", "3", "--f2", "1", "--mu", "1/2", "--orders", "4,6,8,10",
    ];
    let (code, out, _) = kamnf(&args);
    assert_eq!(code, 0);
    let row = out.lines().find(|l| l.starts_with("1e-4 ")).unwrap();
    assert!(row.contains("-0.401*") && row.contains("3.383*"), "{row}");
    let row = out.lines().find(|l| l.starts_with("8e-4 ")).unwrap();
    assert!(row.contains(" 4.000 ") && row.contains("2.010*"), "{row}");
    assert!(
        out.contains("rounding noise") && out.contains("--precision dd"),
        "{out}"
    );
    let mut j = args.to_vec();
    j.extend(["--format", "json"]);
    let (_, out, _) = kamnf(&j);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["rows"][0]["r_at_floor"]["4"], true);
    assert_eq!(v["rows"][1]["r_at_floor"]["4"], false);
    assert_eq!(v["rows"][1]["r_at_floor"]["6"], true);
    assert_eq!(v["rows"][4]["r_at_floor"]["6"], false);
    // the paper's data: nothing marked
    let (_, out, _) = kamnf(&["periods"]);
    assert!(!out.contains("noise"), "{out}");
    let rows: Vec<&str> = out
        .lines()
        .filter(|l| l.starts_with(['1', '2', '4', '8']))
        .collect();
    assert_eq!(rows.len(), 5, "{out}");
    assert!(rows.iter().all(|l| !l.contains('*')), "{out}");
}

// ---- item 10: --help offers only formats that work

#[test]
fn help_offers_only_working_formats() {
    for cmd in ["stability", "simulate"] {
        let (code, out, _) = kamnf(&[cmd, "--help"]);
        assert_eq!(code, 0);
        assert!(!out.contains("latex"), "{cmd}: {out}");
        assert!(out.contains("[possible values: text, json]"), "{out}");
        let e = assert_one_line_error(&[cmd, "--format", "latex"]);
        assert!(e.contains("[possible values: text, json]"), "{e}");
    }
}

// ---- item 14: input checks

#[test]
fn normal_form_points_are_checked_like_periods() {
    for at in ["f1=1,f2=3,mu=1/2", "f1=3,f2=0,mu=1/2", "f1=3,f2=-1,mu=1/2"] {
        let e = assert_one_line_error(&["normal-form", "--at", at]);
        assert!(e.contains("need f1 > f2 > 0"), "{e}");
        let f: Vec<&str> = at.split(',').collect();
        let p = assert_one_line_error(&["periods", "--f1", &f[0][3..], "--f2", &f[1][3..]]);
        assert!(p.contains("need f1 > f2 > 0"), "{p}");
    }
}

#[test]
fn conflicting_flags_and_ranges_are_refused() {
    let e = assert_one_line_error(&["stability", "--sweep-Pe", "0:2:3", "--Pe", "1"]);
    assert!(e.contains("cannot be used with"), "{e}");
    let e = assert_one_line_error(&["simulate", "--Pe", "1.5", "--figure", "stabustab"]);
    assert!(e.contains("cannot be used with"), "{e}");
    let e = assert_one_line_error(&["simulate", "--Pe", "1.5", "--full"]);
    assert!(e.contains("cannot be used with"), "{e}");
    let e = assert_one_line_error(&["simulate", "--eps", "0.1"]);
    assert!(e.contains("--Pe"), "{e}");
    let e = assert_one_line_error(&["simulate", "--Pe", "1.5", "--eps", "1e308"]);
    assert!(e.contains("--eps 1e308") && e.contains("0..=100"), "{e}");
    let e = assert_one_line_error(&["simulate", "--threads", "100000"]);
    assert!(e.contains("1..=1024"), "{e}");
    let e = assert_one_line_error(&["simulate", "--threads", "0"]);
    assert!(e.contains("1..=1024"), "{e}");
    let e = assert_one_line_error(&["simulate", "--fraction", "1e300"]);
    assert!(e.contains("--fraction 1e300"), "{e}");
    no_long_numbers(&e);
    let e = assert_one_line_error(&["simulate", "--Pe", "1.5", "--periods", "1e300"]);
    no_long_numbers(&e);
    assert!(e.contains("--periods 1e300"), "{e}");
}

#[test]
fn did_you_mean() {
    let e = assert_one_line_error(&["normal-form", "--ordr", "3"]);
    assert!(e.contains("'--order'"), "{e}");
    let e = assert_one_line_error(&["stabilty"]);
    assert!(e.contains("'stability'"), "{e}");
}

// ---- kamnf --format json is kamnf report --format json

#[test]
fn top_level_format_is_the_reports() {
    let (code, top, _) = kamnf(&["--format", "json"]);
    let (code2, rep, _) = kamnf(&["report", "--format", "json"]);
    assert_eq!((code, code2), (0, 0));
    let strip = |s: &str| {
        let mut v: serde_json::Value = serde_json::from_str(s).unwrap();
        // wall-clock times differ between runs
        fn zero(v: &mut serde_json::Value) {
            match v {
                serde_json::Value::Object(m) => {
                    for (k, x) in m.iter_mut() {
                        if k == "seconds" {
                            *x = serde_json::Value::Null;
                        } else {
                            zero(x);
                        }
                    }
                }
                serde_json::Value::Array(a) => a.iter_mut().for_each(zero),
                _ => {}
            }
        }
        zero(&mut v);
        v
    };
    assert_eq!(strip(&top), strip(&rep));
    assert!(top.starts_with("{\n  \"checks\""), "{top}");
    let e = assert_one_line_error(&["--format", "json", "errata"]);
    assert!(e.contains("cannot be used with"), "{e}");
    // the other formats too
    let (code, tex, _) = kamnf(&["--format", "latex"]);
    assert_eq!(code, 0);
    assert!(tex.starts_with("\\documentclass{article}") && tex.contains("\\section*{Errata}"));
    let (code, text, _) = kamnf(&["--format", "text"]);
    assert_eq!(code, 0);
    assert!(text.starts_with("kamnf: the KAM stability proof"), "{text}");
    let e = assert_one_line_error(&["--format", "yaml"]);
    assert!(e.contains("[possible values: text, latex, json]"), "{e}");
}
