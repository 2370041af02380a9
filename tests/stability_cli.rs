//! `kamnf stability` and `kamnf simulate` end to end: JSON keys, the regions at eq.
//! (numparams), and the one-line exit-2 errors.

mod common;
use common::{assert_one_line_error, assert_png, kamnf};

const NUMPARAMS: [&str; 16] = [
    "--I1", "4", "--I3", "1", "--M1", "1", "--M3", "0.5", "--m", "1", "--l", "1", "--g", "1",
    "--Se", "6",
];

fn stability_json(pe: &str) -> serde_json::Value {
    let mut args = vec!["stability"];
    args.extend(NUMPARAMS);
    args.extend(["--Pe", pe, "--format", "json"]);
    let (code, out, err) = kamnf(&args);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn json_keys_and_regions_at_numparams() {
    let em = stability_json("0.5");
    for k in ["parameters", "region", "c1", "c2", "eigenvalues", "twist"] {
        assert!(em.get(k).is_some(), "missing {k}");
    }
    assert_eq!(em["region"], "em");
    assert_eq!(em["c1"].as_f64().unwrap(), 1.0);
    assert!((em["c2"].as_f64().unwrap() - 4.0).abs() < 1e-12);
    assert_eq!(em["parameters"]["p_e"], 0.5);
    assert_eq!(em["parameters"]["i1"], 4.0);
    assert_eq!(em["eigenvalues"].as_array().unwrap().len(), 4);
    // complex numbers as {"re", "im"} objects (num-complex's own serde form is a pair)
    let z = &em["eigenvalues"][0];
    assert!(
        z["re"].is_f64() && z["im"].is_f64() && z.as_object().unwrap().len() == 2,
        "{z}"
    );
    assert!(em["twist"].is_null());

    let gap = stability_json("1.5");
    assert_eq!(gap["region"], "gap");
    let t = &gap["twist"];
    assert_eq!(t["kam_stable"], true);
    assert_eq!(t["nonzero"], serde_json::json!([4, 6, 8]));
    // the determinants a map by order, as in kamnf twist and kamnf birkhoff
    let d = t["D"].as_object().unwrap();
    assert_eq!(d.keys().collect::<Vec<_>>(), ["4", "6", "8"]);
    assert!((d["4"]["value"].as_f64().unwrap() - 44600.888888888).abs() < 1e-6);
    assert_eq!(d["4"]["nonzero"], true);
    assert!(t["f1"].as_f64().unwrap() > t["f2"].as_f64().unwrap());
    assert!((t["mu"].as_f64().unwrap() + 1.0 / 6.0).abs() < 1e-15);

    assert_eq!(stability_json("2.5")["region"], "unstable");
}

#[test]
fn sweep_prints_regions_and_plots() {
    let dir = std::env::temp_dir().join(format!("kamnf-stability-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("regions.svg");
    let (code, out, err) = kamnf(&[
        "stability",
        "--sweep-Pe",
        "0:2.5:6",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    for r in ["em", "boundary-C1", "gap", "boundary-C2", "unstable"] {
        assert!(out.contains(r), "{r} missing:\n{out}");
    }
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.starts_with("<svg") && s.contains(">√C1</text>"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sweep_plots_as_png_by_the_extension() {
    let dir = std::env::temp_dir().join(format!("kamnf-stability-png-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let png = dir.join("r.png");
    let (code, out, err) = kamnf(&[
        "stability",
        "--sweep-Pe",
        "0:2.5:26",
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("plot written to"), "{out}");
    // one column of two 460 x 300 panels under a 30-unit caption, at 2 pixels a unit
    assert_eq!(assert_png(&png), (920, 1260));
    let jpg = dir.join("r.jpg");
    let err = assert_one_line_error(&[
        "stability",
        "--sweep-Pe",
        "0:2.5:26",
        "--plot",
        jpg.to_str().unwrap(),
    ]);
    assert!(err.contains(".svg or .png"), "{err}");
    assert!(!jpg.exists());
    std::fs::remove_dir_all(&dir).ok();
}

fn one_line_error(args: &[&str], needle: &str) {
    let err = assert_one_line_error(args);
    assert!(err.contains(needle), "{args:?}: {err}");
}

#[test]
fn bad_input_is_a_one_line_error_with_exit_code_2() {
    // eq. (param)
    one_line_error(&["stability", "--I1", "0", "--Pe", "1"], "eq. (param)");
    one_line_error(&["stability", "--M3", "-1", "--Pe", "1"], "eq. (param)");
    one_line_error(
        &["stability", "--m", "3", "--Pe", "1"],
        "I1 M1 - m^2 l^2 > 0",
    );
    one_line_error(&["stability"], "--Pe");
    one_line_error(&["stability", "--sweep-Pe", "0:1"], "a:b:n");
    // outside the chart, non-positive time step
    one_line_error(
        &["simulate", "--Pe", "0.5", "--q1", "1"],
        "outside the chart",
    );
    one_line_error(
        &["simulate", "--Pe", "0.5", "--q1", "-1.5"],
        "outside the chart",
    );
    one_line_error(&["simulate", "--dt", "0"], "not a positive time step");
    one_line_error(
        &["simulate", "--Pe", "1.5", "--dt", "-0.1"],
        "not a positive time step",
    );
    one_line_error(
        &["simulate", "--Pe", "1.5", "--eps", "-0.05"],
        "eps = -0.05 is negative",
    );
}

#[test]
fn single_simulation_runs() {
    let (code, out, err) = kamnf(&[
        "simulate",
        "--Pe",
        "1.5",
        "--periods",
        "20",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["max_r"].as_f64().unwrap() > 0.04);
    assert!(v["final_delta_h"].as_f64().unwrap() < 0.0);
    assert_eq!(v["parameters"]["s_e"], 6.0, "{out}");
    assert_eq!(v["parameters"]["i1"], 4.0, "{out}");
}

/// A single run at a vehicle of the user's: the same parameters as `kamnf stability`, named
/// in the output, and a different motion than at eq. (numparams).
#[test]
fn single_simulation_at_another_vehicle() {
    let vehicle = [
        "--I1", "3", "--M1", "2", "--M3", "0.7", "--m", "1.2", "--l", "0.4", "--g", "9.81", "--Se",
        "4",
    ];
    let run = |extra: &[&str]| {
        let mut args = vec!["simulate", "--Pe", "1.2", "--periods", "50"];
        args.extend_from_slice(extra);
        let (code, out, err) = kamnf(&args);
        assert_eq!(code, 0, "{err}");
        out
    };
    let theirs = run(&vehicle);
    assert!(
        theirs.starts_with(
            "One run at I1 = 3, I3 = 1, M1 = 2, M3 = 0.7, m = 1.2, l = 0.4, g = 9.81, S_e = 4,"
        ),
        "{theirs}"
    );
    let ours = run(&[]);
    assert!(ours.starts_with("One run at eq. (numparams),"), "{ours}");
    let max_r = |s: &str| s.lines().nth(1).unwrap().to_string();
    assert_ne!(max_r(&theirs), max_r(&ours));
    let mut json = vehicle.to_vec();
    json.extend_from_slice(&["--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&run(&json)).unwrap();
    assert_eq!(v["parameters"]["s_e"], 4.0);
    assert_eq!(v["parameters"]["m1"], 2.0);
    assert_eq!(v["parameters"]["p_e"], 1.2);
    // the figures are the paper's: vehicle parameters there are refused, not ignored
    one_line_error(&["simulate", "--I1", "3"], "apply to a single run (--Pe)");
    one_line_error(&["simulate", "--Pe", "1", "--m", "3"], "eq. (param)");
    one_line_error(&["simulate", "--Pe", "1", "--Se", "nan"], "S_e = NaN");
}

#[test]
fn simulate_dissipation_option() {
    // eq. (dvf1) blows up in the gap within ~150 periods; the paper's eq. (dvf2) does not
    let one = |d: &str| {
        let (code, out, err) = kamnf(&[
            "simulate",
            "--Pe",
            "1.5",
            "--periods",
            "200",
            "--dissipation",
            d,
            "--format",
            "json",
        ]);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str::<serde_json::Value>(&out).unwrap()
    };
    let v1 = one("dvf1");
    assert_eq!(v1["parameters"]["dissipation"], "dvf1");
    assert!(v1["stopped_at"].as_f64().unwrap() < 600.0);
    let v2 = one("dvf2");
    assert_eq!(v2["parameters"]["dissipation"], "dvf2");
    assert!(v2["stopped_at"].is_null());
    let (code, out, _) = kamnf(&[
        "simulate",
        "--Pe",
        "1.5",
        "--periods",
        "200",
        "--dissipation",
        "dvf1",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("dissipation eq. (dvf1)"), "{out}");
    one_line_error(
        &["simulate", "--Pe", "1.5", "--dissipation", "dvf3"],
        "dvf3",
    );
}
