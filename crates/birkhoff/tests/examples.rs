//! Every shipped problem file reads and validates.

use kamnf_birkhoff::problem::Problem;

#[test]
fn every_example_problem_reads() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let text = std::fs::read_to_string(&path).unwrap();
            let p = Problem::from_toml(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(p.degrees_of_freedom() >= 2, "{}", path.display());
            n += 1;
        }
    }
    assert!(n >= 5, "{n} example problems");
}
