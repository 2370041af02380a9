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

/// A valid PNG, decoded by the png crate (which checks every chunk's CRC and the zlib
/// stream): 8-bit RGB, not interlaced, and not blank (a figure has ink); its (width, height).
#[allow(dead_code)] // not every test file writes plots
pub fn assert_png(path: &std::path::Path) -> (u32, u32) {
    let b = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut r = png::Decoder::new(std::io::Cursor::new(&b))
        .read_info()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut buf = vec![0; r.output_buffer_size()];
    let info = r
        .next_frame(&mut buf)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgb, png::BitDepth::Eight),
        "{}: 8-bit RGB",
        path.display()
    );
    assert!(!r.info().interlaced, "{}: not interlaced", path.display());
    let ink = buf[..info.buffer_size()]
        .iter()
        .filter(|&&v| v < 128)
        .count();
    assert!(ink > 1000, "{}: {ink} dark samples", path.display());
    (info.width, info.height)
}
