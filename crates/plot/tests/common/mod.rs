//! Independent readers for the tests: a naive inflater (stored and fixed-Huffman blocks, as
//! RFC 1951 describes them, written for clarity rather than speed), bitwise CRC-32 and
//! Adler-32, and a PNG decoder for 8-bit RGB.

#![allow(dead_code)] // not every test file uses every reader

/// CRC-32 bit by bit (no table).
pub fn crc32_bitwise(data: &[u8]) -> u32 {
    let mut c = 0xFFFF_FFFFu32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            let mask = (c & 1).wrapping_neg();
            c = (c >> 1) ^ (0xEDB8_8320 & mask);
        }
    }
    !c
}

/// Adler-32 with a reduction after every byte.
pub fn adler32_naive(data: &[u8]) -> u32 {
    let (mut a, mut b) = (1u32, 0u32);
    for &x in data {
        a = (a + x as u32) % 65521;
        b = (b + a) % 65521;
    }
    (b << 16) | a
}

struct BitReader<'a> {
    d: &'a [u8],
    pos: usize, // in bits
}

impl BitReader<'_> {
    fn bit(&mut self) -> u32 {
        let byte = *self.d.get(self.pos / 8).expect("deflate stream ends early");
        let b = (byte >> (self.pos % 8)) & 1;
        self.pos += 1;
        b as u32
    }

    /// `n` bits, first bit least significant (extra bits, header fields).
    fn bits(&mut self, n: u32) -> u32 {
        (0..n).fold(0, |v, i| v | self.bit() << i)
    }

    /// `n` more bits of a Huffman code, first bit most significant.
    fn code(&mut self, mut v: u32, n: u32) -> u32 {
        for _ in 0..n {
            v = v << 1 | self.bit();
        }
        v
    }

    fn align(&mut self) {
        self.pos = self.pos.div_ceil(8) * 8;
    }
}

const LEN_BASE: [usize; 29] = [
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131,
    163, 195, 227, 258,
];
const DIST_BASE: [usize; 30] = [
    1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025, 1537,
    2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577,
];

fn len_extra(i: usize) -> u32 {
    if i < 8 || i == 28 {
        0
    } else {
        (i as u32 - 4) / 4
    }
}

fn dist_extra(i: usize) -> u32 {
    if i < 4 {
        0
    } else {
        (i as u32 - 2) / 2
    }
}

/// Decodes one literal/length symbol of the fixed code (RFC 1951, 3.2.6).
fn fixed_symbol(r: &mut BitReader) -> usize {
    let c = r.code(0, 7);
    if c <= 0b0010111 {
        return 256 + c as usize;
    }
    let c = r.code(c, 1);
    if (0b0011_0000..=0b1011_1111).contains(&c) {
        return (c - 0b0011_0000) as usize;
    }
    if (0b1100_0000..=0b1100_0111).contains(&c) {
        return 280 + (c - 0b1100_0000) as usize;
    }
    let c = r.code(c, 1);
    assert!(
        (0b1_1001_0000..=0b1_1111_1111).contains(&c),
        "bad code {c:b}"
    );
    144 + (c - 0b1_1001_0000) as usize
}

/// Inflates a raw deflate stream made of stored and fixed-Huffman blocks; also returns the
/// number of blocks of each type (stored, fixed) and the bytes consumed.
pub fn inflate(d: &[u8]) -> (Vec<u8>, [usize; 2], usize) {
    let mut r = BitReader { d, pos: 0 };
    let mut out = Vec::new();
    let mut kinds = [0, 0];
    loop {
        let last = r.bit();
        match r.bits(2) {
            0 => {
                kinds[0] += 1;
                r.align();
                let len = r.bits(16) as usize;
                let nlen = r.bits(16) as usize;
                assert_eq!(len, !nlen & 0xFFFF, "stored block LEN/NLEN");
                for _ in 0..len {
                    out.push(r.bits(8) as u8);
                }
            }
            1 => {
                kinds[1] += 1;
                loop {
                    let s = fixed_symbol(&mut r);
                    match s {
                        0..=255 => out.push(s as u8),
                        256 => break,
                        257..=285 => {
                            let i = s - 257;
                            let len = LEN_BASE[i] + r.bits(len_extra(i)) as usize;
                            let di = r.code(0, 5) as usize;
                            assert!(di < 30, "distance code {di}");
                            let dist = DIST_BASE[di] + r.bits(dist_extra(di)) as usize;
                            assert!(dist <= out.len() && dist <= 32768, "distance {dist}");
                            for _ in 0..len {
                                out.push(out[out.len() - dist]);
                            }
                        }
                        _ => panic!("literal/length symbol {s}"),
                    }
                }
            }
            t => panic!("block type {t} (the encoder writes stored and fixed blocks)"),
        }
        if last == 1 {
            break;
        }
    }
    (out, kinds, r.pos.div_ceil(8))
}

/// Unpacks a zlib stream, checking its header and Adler-32.
pub fn unzlib(z: &[u8]) -> Vec<u8> {
    assert_eq!(z[0] & 0x0F, 8, "CM = deflate");
    assert_eq!((z[0] as u32 * 256 + z[1] as u32) % 31, 0, "FCHECK");
    assert_eq!(z[1] & 0x20, 0, "no preset dictionary");
    let (out, _, used) = inflate(&z[2..]);
    let tail = &z[2 + used..];
    assert_eq!(tail.len(), 4, "Adler-32 ends the stream");
    assert_eq!(
        u32::from_be_bytes(tail.try_into().unwrap()),
        adler32_naive(&out),
        "Adler-32"
    );
    out
}

/// A decoded 8-bit RGB PNG.
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub rgb: Vec<u8>,
}

impl Image {
    pub fn pixel(&self, x: usize, y: usize) -> [u8; 3] {
        let i = 3 * (y * self.width + x);
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }
}

/// The chunks of a PNG file, each CRC checked: (type, body).
pub fn chunks(png: &[u8]) -> Vec<([u8; 4], Vec<u8>)> {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "signature");
    let mut out = Vec::new();
    let mut i = 8;
    while i < png.len() {
        let len = u32::from_be_bytes(png[i..i + 4].try_into().unwrap()) as usize;
        let kind: [u8; 4] = png[i + 4..i + 8].try_into().unwrap();
        let body = png[i + 8..i + 8 + len].to_vec();
        let crc = u32::from_be_bytes(png[i + 8 + len..i + 12 + len].try_into().unwrap());
        assert_eq!(
            crc,
            crc32_bitwise(&png[i + 4..i + 8 + len]),
            "CRC of {kind:?}"
        );
        out.push((kind, body));
        i += 12 + len;
    }
    assert_eq!(i, png.len());
    out
}

fn paeth(a: u8, b: u8, c: u8) -> u8 {
    let p = a as i32 + b as i32 - c as i32;
    let (pa, pb, pc) = (
        (p - a as i32).abs(),
        (p - b as i32).abs(),
        (p - c as i32).abs(),
    );
    if pa <= pb && pa <= pc {
        a
    } else if pb <= pc {
        b
    } else {
        c
    }
}

/// Decodes a PNG of 8-bit RGB without interlacing (what the encoder writes).
pub fn decode(png: &[u8]) -> Image {
    let ch = chunks(png);
    assert_eq!(&ch[0].0, b"IHDR");
    assert_eq!(&ch.last().unwrap().0, b"IEND");
    let h = &ch[0].1;
    let width = u32::from_be_bytes(h[0..4].try_into().unwrap()) as usize;
    let height = u32::from_be_bytes(h[4..8].try_into().unwrap()) as usize;
    assert_eq!(&h[8..], &[8, 2, 0, 0, 0], "8-bit RGB, no interlace");
    let z: Vec<u8> = ch
        .iter()
        .filter(|c| &c.0 == b"IDAT")
        .flat_map(|c| c.1.clone())
        .collect();
    let raw = unzlib(&z);
    let stride = 3 * width;
    assert_eq!(raw.len(), height * (stride + 1));
    let mut rgb = vec![0u8; height * stride];
    for y in 0..height {
        let f = raw[y * (stride + 1)];
        let line = &raw[y * (stride + 1) + 1..(y + 1) * (stride + 1)];
        for x in 0..stride {
            let a = if x >= 3 { rgb[y * stride + x - 3] } else { 0 };
            let b = if y > 0 { rgb[(y - 1) * stride + x] } else { 0 };
            let c = if x >= 3 && y > 0 {
                rgb[(y - 1) * stride + x - 3]
            } else {
                0
            };
            let pred = match f {
                0 => 0,
                1 => a,
                2 => b,
                3 => ((a as u16 + b as u16) / 2) as u8,
                4 => paeth(a, b, c),
                _ => panic!("filter type {f}"),
            };
            rgb[y * stride + x] = line[x].wrapping_add(pred);
        }
    }
    Image { width, height, rgb }
}
