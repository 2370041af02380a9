//! The printed normal form (proof of Th:KAMUWV, step 3) against the engine.

use kamnf_birkhoff::invariant_route::route::symbolic;
use kamnf_paper::normal_form::{normal_form_errata, read_printed, swap_w, PRINTED_H};

#[test]
fn printed_h4_h6_h8_are_the_engines_with_w1_and_w2_exchanged_and_h8_negated() {
    let nf = symbolic(4).unwrap();
    for ph in PRINTED_H {
        let r = read_printed(ph).unwrap();
        assert_ne!(r.h, nf.h[ph.k], "H{} as printed", 2 * ph.k);
        let fixed = if ph.k == 4 {
            swap_w(&r.h).neg()
        } else {
            swap_w(&r.h)
        };
        assert_eq!(fixed, nf.h[ph.k], "H{} with w1 <-> w2", 2 * ph.k);
    }
}

#[test]
fn errata_list_names_every_disagreement() {
    let nf = symbolic(4).unwrap();
    let e = normal_form_errata(&nf).unwrap();
    for x in &e {
        eprintln!("{} | {} | {} | {}", x.item, x.kind, x.printed, x.computed);
    }
    let kinds: Vec<(&str, &str)> = e
        .iter()
        .map(|x| (x.item.as_str(), x.kind.as_str()))
        .collect();
    assert!(kinds.contains(&("H4 (proof of Th:KAMUWV, step 3)", "label")));
    assert!(kinds.contains(&("H6 (proof of Th:KAMUWV, step 3)", "exponent")));
    for k in ["H4", "H6", "H8"] {
        assert!(
            kinds.contains(&(format!("{k} (proof of Th:KAMUWV, step 3)").as_str(), "swap")),
            "{k}"
        );
    }
    assert!(kinds.contains(&(
        "linearisation matrix, row 1, column 2 (proof of Th:KAMUWV, step 2)",
        "subscript"
    )));
    assert!(kinds.contains(&("H8 (proof of Th:KAMUWV, step 3)", "sign")));
    assert_eq!(e.len(), 7, "no other disagreement");
    assert!(e
        .iter()
        .filter(|x| x.kind == "swap")
        .all(|x| x.explanation.contains("gives the engine's value")));
}

#[test]
fn printed_d4_d6_d8_are_the_engines() {
    use kamnf_paper::normal_form::PRINTED_D;
    use kamnf_poly::parse::parse_param;
    use kamnf_twist::determinants::twist_determinant;
    let nf = symbolic(4).unwrap();
    let s = kamnf_birkhoff::invariant_route::scalar::paper_space();
    for (k, printed) in PRINTED_D {
        let d = twist_determinant(&nf.h[*k], &nf.omega).unwrap();
        assert_eq!(d, parse_param(&s, printed).unwrap(), "D{}", 2 * k);
        // and the printed H, read literally, would give a different D
        let ph = PRINTED_H.iter().find(|p| p.k == *k).unwrap();
        let literal = twist_determinant(&read_printed(ph).unwrap().h, &nf.omega).unwrap();
        assert_ne!(literal, d, "D{} from the printed H", 2 * k);
    }
}
