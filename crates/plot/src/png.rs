//! A PNG encoder: 8-bit RGB, one IDAT chunk, zlib stream by our own deflate (LZ77 with hash
//! chains; each block fixed-Huffman or stored, whichever is shorter). Deterministic: the
//! same pixels give the same bytes.

/// The CRC-32 of PNG chunks and zip (polynomial 0xEDB88320, reflected).
pub fn crc32(data: &[u8]) -> u32 {
    crc32_update(0xFFFF_FFFF, data) ^ 0xFFFF_FFFF
}

fn crc32_table() -> [u32; 256] {
    let mut t = [0u32; 256];
    for (n, e) in t.iter_mut().enumerate() {
        let mut c = n as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
        *e = c;
    }
    t
}

fn crc32_update(mut c: u32, data: &[u8]) -> u32 {
    let t = crc32_table();
    for &b in data {
        c = t[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8);
    }
    c
}

/// The Adler-32 checksum of zlib streams.
pub fn adler32(data: &[u8]) -> u32 {
    const MOD: u32 = 65521;
    let (mut a, mut b) = (1u32, 0u32);
    // 5552 bytes keep b below 2^32 before the reduction
    for chunk in data.chunks(5552) {
        for &x in chunk {
            a += x as u32;
            b += a;
        }
        a %= MOD;
        b %= MOD;
    }
    (b << 16) | a
}

/// Bits into bytes, least significant bit first (deflate's order).
struct Bits {
    out: Vec<u8>,
    acc: u64,
    n: u32,
}

impl Bits {
    fn new() -> Bits {
        Bits {
            out: Vec::new(),
            acc: 0,
            n: 0,
        }
    }

    /// The low `n` bits of `v`, first bit first.
    fn put(&mut self, v: u32, n: u32) {
        self.acc |= (v as u64) << self.n;
        self.n += n;
        while self.n >= 8 {
            self.out.push(self.acc as u8);
            self.acc >>= 8;
            self.n -= 8;
        }
    }

    /// A Huffman code of `len` bits, most significant bit first.
    fn code(&mut self, code: u32, len: u32) {
        self.put(code.reverse_bits() >> (32 - len), len);
    }

    /// Pads to a byte boundary.
    fn align(&mut self) {
        if self.n > 0 {
            self.put(0, 8 - self.n);
        }
    }
}

const LEN_BASE: [u16; 29] = [
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131,
    163, 195, 227, 258,
];
const LEN_EXTRA: [u8; 29] = [
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0,
];
const DIST_BASE: [u16; 30] = [
    1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025, 1537,
    2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577,
];
const DIST_EXTRA: [u8; 30] = [
    0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13,
    13,
];

/// The (length code index, extra value) of a match length 3..=258.
fn len_code(len: u16) -> (usize, u16) {
    let i = LEN_BASE.partition_point(|&b| b <= len) - 1;
    (i, len - LEN_BASE[i])
}

/// The (distance code, extra value) of a distance 1..=32768.
fn dist_code(d: u16) -> (usize, u16) {
    let i = DIST_BASE.partition_point(|&b| b <= d) - 1;
    (i, d - DIST_BASE[i])
}

/// The fixed Huffman code (code, length) of literal/length symbol `s` (RFC 1951, 3.2.6).
fn fixed_lit(s: usize) -> (u32, u32) {
    match s {
        0..=143 => (0x30 + s as u32, 8),
        144..=255 => (0x190 + (s as u32 - 144), 9),
        256..=279 => (s as u32 - 256, 7),
        _ => (0xC0 + (s as u32 - 280), 8),
    }
}

/// An LZ77 token: a literal byte, or a match (length, distance).
#[derive(Clone, Copy, Debug)]
enum Token {
    Lit(u8),
    Match(u16, u16),
}

const WINDOW: usize = 1 << 15;
const MIN_MATCH: usize = 3;
const MAX_MATCH: usize = 258;
const HASH_BITS: u32 = 15;
/// Candidates looked at per position.
const MAX_CHAIN: usize = 48;

fn hash(d: &[u8], i: usize) -> usize {
    let v = (d[i] as u32) << 16 | (d[i + 1] as u32) << 8 | d[i + 2] as u32;
    (v.wrapping_mul(0x9E37_79B1) >> (32 - HASH_BITS)) as usize
}

/// Greedy LZ77 with hash chains over a 32 KiB window.
fn lz77(d: &[u8]) -> Vec<Token> {
    let mut head = vec![usize::MAX; 1 << HASH_BITS];
    let mut prev = vec![usize::MAX; WINDOW];
    let mut out = Vec::new();
    let insert = |head: &mut Vec<usize>, prev: &mut Vec<usize>, i: usize| {
        if i + MIN_MATCH <= d.len() {
            let h = hash(d, i);
            prev[i % WINDOW] = head[h];
            head[h] = i;
        }
    };
    let mut i = 0;
    while i < d.len() {
        let (mut best, mut dist) = (0, 0);
        if i + MIN_MATCH <= d.len() {
            let max = (d.len() - i).min(MAX_MATCH);
            let mut cand = head[hash(d, i)];
            let mut chain = 0;
            while cand != usize::MAX && i - cand <= WINDOW && chain < MAX_CHAIN {
                if d[cand + best] == d[i + best] || best == 0 {
                    let l = d[cand..cand + max]
                        .iter()
                        .zip(&d[i..i + max])
                        .take_while(|(a, b)| a == b)
                        .count();
                    if l > best {
                        best = l;
                        dist = i - cand;
                        if l == max {
                            break;
                        }
                    }
                }
                let p = prev[cand % WINDOW];
                // the chain only goes backwards; a slot reused by a newer position ends it
                if p == usize::MAX || p >= cand {
                    break;
                }
                cand = p;
                chain += 1;
            }
        }
        if best >= MIN_MATCH {
            out.push(Token::Match(best as u16, dist as u16));
            for j in i..i + best {
                insert(&mut head, &mut prev, j);
            }
            i += best;
        } else {
            out.push(Token::Lit(d[i]));
            insert(&mut head, &mut prev, i);
            i += 1;
        }
    }
    out
}

/// Bits of a token in fixed-Huffman coding.
fn fixed_bits(t: &Token) -> usize {
    match *t {
        Token::Lit(b) => fixed_lit(b as usize).1 as usize,
        Token::Match(l, d) => {
            let (li, _) = len_code(l);
            let (di, _) = dist_code(d);
            fixed_lit(257 + li).1 as usize + LEN_EXTRA[li] as usize + 5 + DIST_EXTRA[di] as usize
        }
    }
}

fn token_len(t: &Token) -> usize {
    match *t {
        Token::Lit(_) => 1,
        Token::Match(l, _) => l as usize,
    }
}

/// Tokens a block.
const BLOCK_TOKENS: usize = 1 << 14;

/// A raw deflate stream (RFC 1951) of `data`.
pub fn deflate(data: &[u8]) -> Vec<u8> {
    let tokens = lz77(data);
    let mut w = Bits::new();
    let mut pos = 0; // input offset of the block
    let blocks: Vec<&[Token]> = tokens.chunks(BLOCK_TOKENS).collect();
    if blocks.is_empty() {
        // one empty fixed block
        w.put(1, 1);
        w.put(1, 2);
        let (c, l) = fixed_lit(256);
        w.code(c, l);
    }
    for (k, block) in blocks.iter().enumerate() {
        let last = (k + 1 == blocks.len()) as u32;
        let n: usize = block.iter().map(token_len).sum();
        let fixed = 3 + block.iter().map(fixed_bits).sum::<usize>() + 7;
        // stored: per 65535 bytes a header (3 bits, padding, LEN and NLEN)
        let stored = 8 * (n + 5 * n.div_ceil(65535).max(1)) + 8;
        if stored < fixed {
            let chunks: Vec<&[u8]> = data[pos..pos + n].chunks(65535).collect();
            for (j, c) in chunks.iter().enumerate() {
                w.put(last & (j + 1 == chunks.len()) as u32, 1);
                w.put(0, 2);
                w.align();
                let len = c.len() as u32;
                w.put(len, 16);
                w.put(!len & 0xFFFF, 16);
                w.out.extend_from_slice(c);
            }
        } else {
            w.put(last, 1);
            w.put(1, 2);
            for t in *block {
                match *t {
                    Token::Lit(b) => {
                        let (c, l) = fixed_lit(b as usize);
                        w.code(c, l);
                    }
                    Token::Match(len, d) => {
                        let (li, le) = len_code(len);
                        let (c, l) = fixed_lit(257 + li);
                        w.code(c, l);
                        w.put(le as u32, LEN_EXTRA[li] as u32);
                        let (di, de) = dist_code(d);
                        w.code(di as u32, 5);
                        w.put(de as u32, DIST_EXTRA[di] as u32);
                    }
                }
            }
            let (c, l) = fixed_lit(256);
            w.code(c, l);
        }
        pos += n;
    }
    w.align();
    w.out
}

/// A zlib stream (RFC 1950): header, deflate, Adler-32.
pub fn zlib(data: &[u8]) -> Vec<u8> {
    let mut out = vec![0x78, 0x9C];
    out.extend(deflate(data));
    out.extend(adler32(data).to_be_bytes());
    out
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], body: &[u8]) {
    out.extend((body.len() as u32).to_be_bytes());
    let start = out.len();
    out.extend_from_slice(kind);
    out.extend_from_slice(body);
    let crc = crc32(&out[start..]);
    out.extend(crc.to_be_bytes());
}

fn paeth(a: u8, b: u8, c: u8) -> u8 {
    let p = a as i16 + b as i16 - c as i16;
    let (pa, pb, pc) = (
        (p - a as i16).abs(),
        (p - b as i16).abs(),
        (p - c as i16).abs(),
    );
    if pa <= pb && pa <= pc {
        a
    } else if pb <= pc {
        b
    } else {
        c
    }
}

/// Row `row` filtered with PNG filter type `t` (0 none, 1 sub, 2 up, 3 average, 4 paeth)
/// against the row above `up` (zeros for the first row), appended to `out`.
fn filter(t: u8, row: &[u8], up: &[u8], out: &mut Vec<u8>) {
    out.push(t);
    let n = row.len().min(3);
    match t {
        0 => out.extend_from_slice(row),
        1 => {
            out.extend_from_slice(&row[..n]);
            out.extend(row[3..].iter().zip(row).map(|(x, a)| x.wrapping_sub(*a)));
        }
        2 => out.extend(row.iter().zip(up).map(|(x, b)| x.wrapping_sub(*b))),
        3 => {
            out.extend(row[..n].iter().zip(up).map(|(x, b)| x.wrapping_sub(b / 2)));
            out.extend(
                row[3..]
                    .iter()
                    .zip(&up[3..])
                    .zip(row)
                    .map(|((x, b), a)| x.wrapping_sub(((*a as u16 + *b as u16) / 2) as u8)),
            );
        }
        _ => {
            out.extend(row[..n].iter().zip(up).map(|(x, b)| x.wrapping_sub(*b)));
            out.extend(
                row[3..]
                    .iter()
                    .zip(&up[3..])
                    .zip(row.iter().zip(up))
                    .map(|((x, b), (a, c))| x.wrapping_sub(paeth(*a, *b, *c))),
            );
        }
    }
}

/// The PNG file of a `width` x `height` image, `rgb` row by row, 3 bytes a pixel. Each row
/// gets the filter whose output has the least sum of absolute (signed) values, the usual
/// heuristic; ties go to the lower filter type.
pub fn encode(width: usize, height: usize, rgb: &[u8]) -> Vec<u8> {
    assert_eq!(rgb.len(), width * height * 3, "pixel buffer size");
    let stride = width * 3;
    let zero = vec![0u8; stride];
    let mut raw = Vec::with_capacity((stride + 1) * height);
    let mut cand = Vec::with_capacity(stride + 1);
    for y in 0..height {
        let row = &rgb[y * stride..(y + 1) * stride];
        let up = if y == 0 {
            &zero[..]
        } else {
            &rgb[(y - 1) * stride..y * stride]
        };
        let mut best: Option<(u64, u8)> = None;
        for t in 0..5u8 {
            cand.clear();
            filter(t, row, up, &mut cand);
            let score: u64 = cand[1..]
                .iter()
                .map(|&b| (b as i8).unsigned_abs() as u64)
                .sum();
            if best.is_none_or(|(s, _)| score < s) {
                best = Some((score, t));
            }
        }
        filter(best.map_or(0, |b| b.1), row, up, &mut raw);
    }
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend((width as u32).to_be_bytes());
    ihdr.extend((height as u32).to_be_bytes());
    ihdr.extend([8, 2, 0, 0, 0]); // 8 bits, RGB, deflate, adaptive filters, no interlace
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &zlib(&raw));
    chunk(&mut out, b"IEND", &[]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn length_and_distance_codes() {
        assert_eq!(len_code(3), (0, 0));
        assert_eq!(len_code(12), (8, 1));
        assert_eq!(len_code(257), (27, 30));
        assert_eq!(len_code(258), (28, 0));
        assert_eq!(dist_code(1), (0, 0));
        assert_eq!(dist_code(6), (4, 1));
        assert_eq!(dist_code(32768), (29, 8191));
    }

    #[test]
    fn repetitive_data_compresses_and_random_data_is_stored() {
        let white = vec![255u8; 100_000];
        assert!(deflate(&white).len() < 1000);
        let mut x = 1u32;
        let noise: Vec<u8> = (0..100_000)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 17;
                x ^= x << 5;
                x as u8
            })
            .collect();
        let d = deflate(&noise);
        // stored blocks: 5 bytes of header per block of 16384 tokens
        assert!(d.len() <= noise.len() + 5 * 7, "{}", d.len());
    }
}
