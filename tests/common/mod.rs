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

/// CRC-32 bit by bit, independent of the encoder's table.
#[allow(dead_code)]
fn crc32(data: &[u8]) -> u32 {
    let mut c = 0xFFFF_FFFFu32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            c = (c >> 1) ^ (0xEDB8_8320 & (c & 1).wrapping_neg());
        }
    }
    !c
}

/// A valid PNG: the signature, chunks whose CRCs verify, IHDR first (8-bit RGB) with the
/// returned (width, height), IDAT, IEND last.
#[allow(dead_code)] // not every test file writes plots
pub fn assert_png(path: &std::path::Path) -> (u32, u32) {
    let b = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(
        &b[..8],
        b"\x89PNG\r\n\x1a\n",
        "{}: signature",
        path.display()
    );
    let mut kinds = Vec::new();
    let mut i = 8;
    while i + 12 <= b.len() {
        let len = u32::from_be_bytes(b[i..i + 4].try_into().unwrap()) as usize;
        let body = &b[i + 4..i + 8 + len];
        let crc = u32::from_be_bytes(b[i + 8 + len..i + 12 + len].try_into().unwrap());
        assert_eq!(crc, crc32(body), "CRC of chunk {}", kinds.len());
        kinds.push(String::from_utf8_lossy(&body[..4]).into_owned());
        i += 12 + len;
    }
    assert_eq!(i, b.len(), "chunks fill the file");
    assert_eq!(kinds.first().map(String::as_str), Some("IHDR"));
    assert_eq!(kinds.last().map(String::as_str), Some("IEND"));
    assert!(kinds.iter().any(|k| k == "IDAT"), "{kinds:?}");
    assert_eq!(&b[24..29], &[8, 2, 0, 0, 0], "8-bit RGB, no interlace");
    (
        u32::from_be_bytes(b[16..20].try_into().unwrap()),
        u32::from_be_bytes(b[20..24].try_into().unwrap()),
    )
}
