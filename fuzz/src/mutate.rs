//! Byte-level mutations of a seed file: the classic fuzzer moves (flip a bit, set a byte,
//! insert, delete, duplicate, truncate) plus splicing in tokens that readers get wrong
//! (NaN, overflowing numbers, huge counts, format keywords, binary `u32::MAX`).

use proptest::prelude::*;
use proptest::sample::Index;

/// Tokens spliced into files: numbers at and past every limit, and the keywords that switch
/// a reader's state.
pub const TOKENS: &[&[u8]] = &[
    b"nan",
    b"NaN",
    b"inf",
    b"-inf",
    b"1e308",
    b"1e309",
    b"-1e309",
    b"1e-320",
    b"-0",
    b"0",
    b"-1",
    b"-2147483649",
    b"2147483648",
    b"4294967295",
    b"4294967296",
    b"18446744073709551615",
    b"18446744073709551616",
    b"99999999999999999999999",
    b" ",
    b"\n",
    b"\r\n",
    b"\t",
    b"/",
    b"//",
    b"#",
    b"\\\n",
    b"v ",
    b"f ",
    b"f 1 2 3\n",
    b"f 1 1 1\n",
    b"f -1 -2 -3\n",
    b"f 0 1 2\n",
    b"f 1/2/3 4/5/6\n",
    b"v 1 2\n",
    b"v nan 0 0\n",
    b"ply\n",
    b"format ascii 1.0\n",
    b"format binary_little_endian 1.0\n",
    b"format binary_big_endian 1.0\n",
    b"element vertex 4294967295\n",
    b"element face 4294967295\n",
    b"element vertex 18446744073709551615\n",
    b"element face 2000000000\n",
    b"property list uchar int vertex_indices\n",
    b"property list uint uint vertex_indices\n",
    b"property list int int vertex_indices\n",
    b"property double x\n",
    b"property char x\n",
    b"end_header\n",
    b"solid ",
    b"endsolid",
    b"facet normal 0 0 1\n",
    b"outer loop\n",
    b"vertex 0 0 0\n",
    b"endloop\n",
    b"endfacet\n",
    b"\0",
    b"\xff",
    b"\xff\xff\xff\xff",
    b"\xff\xff\xff\x7f",
    b"\x00\x00\xc0\x7f",
    b"\x00\x00\x80\x7f",
    b"\x00\x00\x00\x00\x00\x00\xf8\x7f",
    b"\xef\xbb\xbf",
    b"\xc3\x28",
];

/// One mutation; positions are fractions of the current length ([`Index`]).
#[derive(Debug, Clone)]
pub enum Mutation {
    /// Flip bit `bit` of the byte at `at`.
    FlipBit { at: Index, bit: u8 },
    /// Set the byte at `at`.
    SetByte { at: Index, byte: u8 },
    /// Insert `TOKENS[token]` at `at`.
    InsertToken { at: Index, token: Index },
    /// Replace `len` bytes at `at` with `TOKENS[token]`.
    ReplaceWithToken { at: Index, len: u8, token: Index },
    /// Insert random bytes at `at`.
    InsertBytes { at: Index, bytes: Vec<u8> },
    /// Delete `len` bytes at `at`.
    Delete { at: Index, len: u16 },
    /// Copy `len` bytes at `from` to `to`.
    Duplicate { from: Index, to: Index, len: u16 },
    /// Cut the file at `at`.
    Truncate { at: Index },
    /// Repeat the whole file `times` times (long files, many elements).
    Repeat { times: u8 },
}

/// A strategy for one mutation, weighted towards the cheap local ones.
pub fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        3 => (any::<Index>(), 0u8..8).prop_map(|(at, bit)| Mutation::FlipBit { at, bit }),
        2 => (any::<Index>(), any::<u8>()).prop_map(|(at, byte)| Mutation::SetByte { at, byte }),
        3 => (any::<Index>(), any::<Index>())
            .prop_map(|(at, token)| Mutation::InsertToken { at, token }),
        3 => (any::<Index>(), 0u8..12, any::<Index>())
            .prop_map(|(at, len, token)| Mutation::ReplaceWithToken { at, len, token }),
        1 => (any::<Index>(), prop::collection::vec(any::<u8>(), 1..16))
            .prop_map(|(at, bytes)| Mutation::InsertBytes { at, bytes }),
        2 => (any::<Index>(), 1u16..64).prop_map(|(at, len)| Mutation::Delete { at, len }),
        1 => (any::<Index>(), any::<Index>(), 1u16..128)
            .prop_map(|(from, to, len)| Mutation::Duplicate { from, to, len }),
        1 => any::<Index>().prop_map(|at| Mutation::Truncate { at }),
        1 => (2u8..6).prop_map(|times| Mutation::Repeat { times }),
    ]
}

/// Up to `max` mutations.
pub fn mutations(max: usize) -> impl Strategy<Value = Vec<Mutation>> {
    prop::collection::vec(mutation(), 0..=max)
}

/// A position in `0..=len` from `at`.
fn pos(at: &Index, len: usize) -> usize {
    if len == 0 { 0 } else { at.index(len + 1) }
}

/// `bytes` with `mutations` applied in turn. Never longer than 64 KiB.
pub fn apply(bytes: &[u8], mutations: &[Mutation]) -> Vec<u8> {
    const MAX_LEN: usize = 64 * 1024;
    let mut b = bytes.to_vec();
    for m in mutations {
        let n = b.len();
        match m {
            Mutation::FlipBit { at, bit } => {
                if n > 0 {
                    b[at.index(n)] ^= 1 << bit;
                }
            }
            Mutation::SetByte { at, byte } => {
                if n > 0 {
                    b[at.index(n)] = *byte;
                }
            }
            Mutation::InsertToken { at, token } => {
                let t = TOKENS[token.index(TOKENS.len())];
                let p = pos(at, n);
                b.splice(p..p, t.iter().copied());
            }
            Mutation::ReplaceWithToken { at, len, token } => {
                let t = TOKENS[token.index(TOKENS.len())];
                let p = pos(at, n);
                let end = (p + *len as usize).min(n);
                b.splice(p..end, t.iter().copied());
            }
            Mutation::InsertBytes { at, bytes } => {
                let p = pos(at, n);
                b.splice(p..p, bytes.iter().copied());
            }
            Mutation::Delete { at, len } => {
                let p = pos(at, n);
                let end = (p + *len as usize).min(n);
                b.drain(p..end);
            }
            Mutation::Duplicate { from, to, len } => {
                let p = pos(from, n);
                let end = (p + *len as usize).min(n);
                let piece: Vec<u8> = b[p..end].to_vec();
                let q = pos(to, n);
                b.splice(q..q, piece);
            }
            Mutation::Truncate { at } => b.truncate(pos(at, n)),
            Mutation::Repeat { times } => {
                let copy = b.clone();
                for _ in 1..*times {
                    b.extend_from_slice(&copy);
                }
            }
        }
        b.truncate(MAX_LEN);
    }
    b
}
