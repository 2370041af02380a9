//! The deflate encoder against the naive inflater of `common`, and the checksums against
//! known values.

mod common;
use common::{adler32_naive, crc32_bitwise, inflate, unzlib};
use kamnf_plot::png::{adler32, crc32, deflate, zlib};

/// xorshift32: deterministic pseudo-random bytes.
fn noise(seed: u32, n: usize) -> Vec<u8> {
    let mut x = seed.max(1);
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            (x >> 24) as u8
        })
        .collect()
}

#[test]
fn checksums_match_known_values() {
    assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    assert_eq!(crc32(b""), 0);
    assert_eq!(
        crc32(b"The quick brown fox jumps over the lazy dog"),
        0x414F_A339
    );
    assert_eq!(adler32(b"Wikipedia"), 0x11E6_0398);
    assert_eq!(adler32(b""), 1);
    // PNG's own example: the CRC of an IEND chunk
    assert_eq!(crc32(b"IEND"), 0xAE42_6082);
    // long inputs: the deferred modulo of adler32 against one per byte
    let long = vec![0xFFu8; 1_000_000];
    assert_eq!(adler32(&long), adler32_naive(&long));
    let r = noise(7, 300_000);
    assert_eq!(crc32(&r), crc32_bitwise(&r));
    assert_eq!(adler32(&r), adler32_naive(&r));
}

#[test]
fn random_strings_round_trip() {
    for (seed, n) in [
        (1, 0),
        (2, 1),
        (3, 2),
        (4, 3),
        (5, 100),
        (6, 4096),
        (7, 70_000),
        (8, 200_000),
    ] {
        let d = noise(seed, n);
        let (out, kinds, used) = inflate(&deflate(&d));
        assert_eq!(out, d, "seed {seed}, {n} bytes");
        assert_eq!(used, deflate(&d).len(), "no trailing bytes");
        if n > 1000 {
            // incompressible: stored blocks, a few bytes of overhead
            assert!(kinds[0] > 0, "{kinds:?}");
            assert!(deflate(&d).len() < n + n / 1000 + 16);
        }
    }
}

#[test]
fn repetitive_strings_round_trip_through_matches() {
    // small alphabets and repeats: matches of every length and many distances
    for seed in 1..40u32 {
        let n = 1 + (seed as usize * 7919) % 50_000;
        let alpha = 1 + seed % 5;
        let mut d: Vec<u8> = noise(seed, n).iter().map(|b| b % alpha as u8).collect();
        // a copy far back (distance close to the window) and one beyond it
        if n > 1000 {
            let head = d[..500].to_vec();
            d.extend(vec![9; 32_000]);
            d.extend(&head);
            d.extend(noise(seed + 100, 40_000));
            d.extend(&head);
        }
        let z = deflate(&d);
        let (out, kinds, _) = inflate(&z);
        assert_eq!(out.len(), d.len(), "seed {seed}");
        assert!(out == d, "seed {seed}");
        assert!(kinds[1] > 0, "seed {seed}: fixed-Huffman blocks {kinds:?}");
    }
}

#[test]
fn zlib_streams_carry_header_and_adler32() {
    let d = b"kamnf kamnf kamnf kamnf".repeat(100);
    let z = zlib(&d);
    assert_eq!(unzlib(&z), d);
    assert!(z.len() < 100, "{}", z.len());
}

#[test]
fn plot_rows_round_trip_and_compress() {
    // the filtered rows of a real figure's PNG
    let f = kamnf_plot::Figure::grid(
        "rows",
        vec![kamnf_plot::Panel {
            title: "sin".into(),
            series: vec![kamnf_plot::Curve::line(
                "sin t",
                (0..200)
                    .map(|i| (i as f64 / 20.0, (i as f64 / 20.0).sin()))
                    .collect(),
                0.8,
            )],
            ..Default::default()
        }],
        1,
    );
    let png = f.png();
    let idat: Vec<u8> = common::chunks(&png)
        .into_iter()
        .filter(|c| &c.0 == b"IDAT")
        .flat_map(|c| c.1)
        .collect();
    let raw = unzlib(&idat);
    // 920 x 660 pixels, a filter byte a row; several filter types in use
    assert_eq!(raw.len(), 660 * (920 * 3 + 1));
    let mut types: Vec<u8> = raw.chunks(920 * 3 + 1).map(|r| r[0]).collect();
    types.sort();
    types.dedup();
    assert!(
        types.len() >= 2 && types.iter().all(|t| *t <= 4),
        "{types:?}"
    );
    // and straight through deflate, fixed-Huffman blocks only, well compressed
    let (out, kinds, _) = inflate(&deflate(&raw));
    assert_eq!(out, raw);
    assert_eq!(kinds[0], 0, "{kinds:?}");
    assert!(
        deflate(&raw).len() * 20 < raw.len(),
        "{}",
        deflate(&raw).len()
    );
}
