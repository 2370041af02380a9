//! Every piece of LaTeX that kamnf emits compiles with pdflatex.
//!
//! pdflatex comes from Debian's texlive-latex-base, which `.ci/run` installs. Without it the
//! test fails under CI (CI=true) and is skipped elsewhere, with a message saying so.

use std::path::Path;
use std::process::Command;

fn kamnf(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_kamnf"))
        .args(args)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "kamnf {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn have_pdflatex() -> bool {
    Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

fn compile(dir: &Path, name: &str, tex: &str) {
    std::fs::write(dir.join(format!("{name}.tex")), tex).unwrap();
    let out = Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            &format!("{name}.tex"),
        ])
        .current_dir(dir)
        .output()
        .expect("pdflatex runs");
    let log = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{name}.tex does not compile:\n{}",
        &log[log.len().saturating_sub(3000)..]
    );
    assert!(dir.join(format!("{name}.pdf")).exists());
    // an overfull box is a formula (or a word) running into the margin or off the page
    let log = std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap();
    let overfull: Vec<&str> = log
        .lines()
        .filter(|l| l.starts_with("Overfull \\hbox"))
        .collect();
    assert!(overfull.is_empty(), "{name}.tex: {overfull:#?}");
}

/// Eq. (HamToBeNormaled) at f1 = 3, f2 = 1, mu = 1/2 in (Q1, P1, Q2, P2), typed in as
/// (q1, p1, q2, p2): a long H with large coefficients for `kamnf birkhoff`.
fn paper_hamiltonian() -> String {
    use kamnf_birkhoff::invariant_route::{linear::hamiltonian_qp, scalar::Params};
    use kamnf_birkhoff::user_hamiltonian::qp_vars;
    let p = Params::at(3.into(), 1.into(), "1/2".parse().unwrap()).unwrap();
    let h = hamiltonian_qp(&p, 4).unwrap();
    kamnf_poly::MPoly::from_terms(&qp_vars(), h.terms().map(|(e, c)| (e, c.clone())))
        .unwrap()
        .to_cas()
}

#[test]
fn every_latex_output_compiles() {
    if !have_pdflatex() {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI must install pdflatex (texlive-latex-base); see .ci/run"
        );
        eprintln!("skipped: pdflatex is not installed (Debian: texlive-latex-base texlive-latex-recommended)");
        return;
    }
    let dir = std::env::temp_dir().join(format!("kamnf-latex-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let docs = [
        ("normal_form", kamnf(&["normal-form", "--format", "latex"])),
        (
            "normal_form_h12",
            kamnf(&["normal-form", "--order", "6", "--format", "latex"]),
        ),
        (
            "normal_form_h16",
            kamnf(&["normal-form", "--order", "8", "--format", "latex"]),
        ),
        (
            "normal_form_at",
            kamnf(&[
                "normal-form",
                "--at",
                "f1=3,f2=1,mu=1/2",
                "--format",
                "latex",
            ]),
        ),
        // the points and orders of issue 14 item 2, each of which ran off the page
        (
            "normal_form_at_thirds",
            kamnf(&[
                "normal-form",
                "--at",
                "f1=7/3,f2=1/5,mu=-11/13",
                "--format",
                "latex",
            ]),
        ),
        (
            "normal_form_at_h12",
            kamnf(&[
                "normal-form",
                "--at",
                "f1=3,f2=1,mu=1/2",
                "--order",
                "6",
                "--format",
                "latex",
            ]),
        ),
        (
            "normal_form_at_h16",
            kamnf(&[
                "normal-form",
                "--at",
                "f1=3,f2=1,mu=1/2",
                "--order",
                "8",
                "--format",
                "latex",
            ]),
        ),
        ("twist", kamnf(&["twist", "--format", "latex"])),
        ("errata", kamnf(&["errata", "--format", "latex"])),
        ("periods", kamnf(&["periods", "--format", "latex"])),
        ("report", kamnf(&["report", "--format", "latex"])),
        (
            "birkhoff",
            kamnf(&[
                "birkhoff",
                "--hamiltonian",
                "(q1^2+p1^2)/2 - 3/7*(q2^2+p2^2)/2 + q1*q2^2 + p1^3/3 - 2*q1*p1*q2*p2 + q2^4",
                "--format",
                "latex",
            ]),
        ),
        (
            "birkhoff_paper",
            kamnf(&[
                "birkhoff",
                "--hamiltonian",
                &paper_hamiltonian(),
                "--format",
                "latex",
            ]),
        ),
    ];
    for (name, tex) in &docs {
        assert!(
            tex.starts_with("\\documentclass"),
            "{name} is a whole document"
        );
        compile(&dir, name, tex);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 14 items 11 and 12: glyphs that LaTeX misprints, formulas typeset as mathematics,
/// and the context each document needs.
#[test]
fn latex_glyphs_formulas_and_context() {
    let twist = kamnf(&["twist", "--order", "5", "--format", "latex"]);
    assert!(twist.contains("D_{6} = "), "{twist}");
    assert!(!twist.contains("^{1}"), "a first power printed as ^1");
    // the formulas of the claims are mathematics, not ASCII with dots
    assert!(
        twist.contains(
            "D4 = H4(w1 = omega2, w2 = omega1) = $128 (f_{1} + f_{2})^{5} (f_{1} - f_{2})^{2} ("
        ),
        "{twist}"
    );
    assert!(twist.contains("R6 = $167772160 (f_{1} - 1)^{7}"));
    let errata = kamnf(&["errata", "--format", "latex"]);
    // the paper's source is typeset, not shown verbatim; computed formulas are mathematics
    assert!(
        errata.contains("Printed: $H_4=8(f_1+f_2)^3\\Bigl("),
        "{errata}"
    );
    assert!(
        !errata.contains("\\textbackslash"),
        "LaTeX source shown verbatim"
    );
    assert!(errata.contains("Printed: $\\frac{1}{2} (f_{1} + f_{1})$"));
    assert!(errata.contains("Computed: $\\frac{f_{1} + f_{2}}{2}$"));
    assert!(errata.contains("Computed: $0.999541055368733061633$"));
    // `|` in text mode is an em dash in OT1
    assert!(errata.contains("log2 \\textbar{}"));
    for line in errata.lines() {
        let text: String = line.split('$').step_by(2).collect();
        assert!(!text.contains('|'), "a text-mode | in {line}");
    }
    let nf = kamnf(&["normal-form", "--format", "latex"]);
    assert!(nf.contains("$w_j = (Q_j^2 + P_j^2)/2$"));
    assert!(nf.contains("multiplier $4 (f_1 - f_2)(f_1 + f_2)$ is ignored"));
    let periods = kamnf(&["periods", "--format", "latex"]);
    assert_eq!(periods.matches("\\begin{tabular}").count(), 1, "one table");
    for part in [
        "$f_1 = $ $\\frac{\\sqrt{5}}{2}$",
        "$f_2 = $ $1$",
        "$\\mu = $ $",
        "$q_0 = $ $(",
        "$p_0 = $ $(",
        "integrated in f64 (double precision)",
    ] {
        assert!(periods.contains(part), "{part} missing from:\n{periods}");
    }
}
