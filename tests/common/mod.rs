//! What every end-to-end test does: run the kamnf binary, and check the error contract.

use std::process::Command;

/// Runs kamnf with `args`: (exit code, stdout, stderr).
pub fn kamnf(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_kamnf"))
        .args(args)
        .output()
        .expect("kamnf runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("UTF-8 output"),
        String::from_utf8(out.stderr).expect("UTF-8 errors"),
    )
}

/// Bad input: exit code 2, nothing on stdout, one line `kamnf: ...` on stderr, which is
/// returned.
#[allow(dead_code)] // not every test file checks errors
pub fn assert_one_line_error(args: &[&str]) -> String {
    let (code, out, err) = kamnf(args);
    assert_eq!(code, 2, "{args:?}: {out}{err}");
    assert!(out.is_empty(), "{args:?} printed {out}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("kamnf: "), "{args:?}: {err}");
    err
}
