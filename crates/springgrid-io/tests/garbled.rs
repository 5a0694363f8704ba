//! No reader panics, whatever the bytes: every truncation and many seeded mutations of valid
//! files, and proptest-generated junk.

use proptest::prelude::*;
use springgrid_io::{
    MeshFormat, read_grid_from_str, read_points_obj_from_str, read_polylines_obj_from_str,
    read_surface_from_bytes,
};

use crate::files;

/// Fixed seed: the mutations are the same on every run.
const SEED: u64 = 0x5eed_0f59_716e_6701;

/// A tiny xorshift generator, so the test needs no RNG crate.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn read_everything(bytes: &[u8], format: MeshFormat) {
    let _ = read_surface_from_bytes(bytes, format);
    if format == MeshFormat::Obj {
        let text = String::from_utf8_lossy(bytes);
        let _ = read_grid_from_str(&text);
        let _ = read_polylines_obj_from_str(&text);
        let _ = read_points_obj_from_str(&text);
    }
}

fn samples() -> Vec<(Vec<u8>, MeshFormat)> {
    let (p, t) = files::fan3();
    vec![
        (files::obj(&p, &t), MeshFormat::Obj),
        (files::ply_ascii(&p, &t), MeshFormat::Ply),
        (files::ply_binary(&p, &t), MeshFormat::Ply),
        (files::stl_ascii(&p, &t), MeshFormat::Stl),
        (files::stl_binary(&p, &t), MeshFormat::Stl),
    ]
}

#[test]
fn samples_are_valid() {
    for (bytes, format) in samples() {
        let m =
            read_surface_from_bytes(&bytes, format).unwrap_or_else(|e| panic!("{format:?}: {e}"));
        assert_eq!(m.triangles().len(), 3, "{format:?}");
        assert_eq!(m.positions().len(), 4, "{format:?}");
    }
}

#[test]
fn every_truncation_is_an_error_or_a_mesh() {
    for (bytes, format) in samples() {
        for n in 0..bytes.len() {
            read_everything(&bytes[..n], format);
        }
    }
}

#[test]
fn seeded_mutations_never_panic() {
    const JUNK: &[u8] = b"0123456789-+./\\ \n\r#efvlpnaix\xff\x00";
    let mut rng = Rng(SEED);
    for (bytes, format) in samples() {
        for _ in 0..3000 {
            let mut b = bytes.clone();
            for _ in 0..1 + rng.below(4) {
                let at = rng.below(b.len());
                match rng.below(4) {
                    0 => b[at] = JUNK[rng.below(JUNK.len())],
                    1 => b.insert(at, JUNK[rng.below(JUNK.len())]),
                    2 => {
                        b.remove(at);
                    }
                    _ => b[at] = rng.next() as u8,
                }
                if b.is_empty() {
                    break;
                }
            }
            read_everything(&b, format);
        }
    }
}

/// Statements built from OBJ-ish pieces, so the parser's deeper paths are reached.
fn obj_like() -> impl Strategy<Value = String> {
    let line = prop_oneof![
        "v( -?[0-9]{1,3}(\\.[0-9]{1,2})?){0,5}",
        "f( -?[0-9]{1,2}(/[0-9]?(/[0-9])?)?){0,6}",
        "l( -?[0-9]{1,2}){0,4}",
        "p( [0-9]{1,2}){0,2}",
        "(#|vt|vn|g|s|o) [a-z0-9 ]{0,8}",
        "[a-z\\\\/ ]{0,6}",
    ];
    proptest::collection::vec(line, 0..24).prop_map(|lines| lines.join("\n"))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        for format in [MeshFormat::Obj, MeshFormat::Ply, MeshFormat::Stl] {
            read_everything(&bytes, format);
        }
        let mut ply = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n".to_vec();
        ply.extend_from_slice(&bytes);
        read_everything(&ply, MeshFormat::Ply);
        let mut stl = vec![0u8; 80];
        stl.extend_from_slice(&((bytes.len() / 50) as u32).to_le_bytes());
        stl.extend_from_slice(&bytes);
        read_everything(&stl, MeshFormat::Stl);
    }

    #[test]
    fn obj_like_text_never_panics(text in obj_like()) {
        read_everything(text.as_bytes(), MeshFormat::Obj);
    }
}
