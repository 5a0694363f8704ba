//! The seed corpus of the reader targets: small valid files of every format the readers
//! know, each a four-triangle square (or a quad split by the reader) with what a real
//! exporter writes around it (comments, normals, texture indices, extra properties).

use springgrid_io::MeshFormat;

/// One seed file: its format and bytes.
#[derive(Debug, Clone)]
pub struct Seed {
    /// Which reader it is for.
    pub format: MeshFormat,
    /// Short name for messages.
    pub name: &'static str,
    /// The file.
    pub bytes: Vec<u8>,
}

/// The unit square's 3 x 3 nodes, a little warped, and its 8 triangles (counter-clockwise).
fn square() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut p = Vec::new();
    for r in 0..3 {
        for c in 0..3 {
            let (x, y) = (c as f64 * 0.5, r as f64 * 0.5);
            p.push([x, y, 0.1 * x * y]);
        }
    }
    let mut t = Vec::new();
    for r in 0..2u32 {
        for c in 0..2u32 {
            let (a, b, cc, d) = (
                3 * r + c,
                3 * r + c + 1,
                3 * (r + 1) + c + 1,
                3 * (r + 1) + c,
            );
            t.push([a, b, cc]);
            t.push([a, cc, d]);
        }
    }
    (p, t)
}

fn obj() -> Vec<u8> {
    let (p, t) = square();
    let mut s = String::from("# exported\no square\nmtllib none.mtl\n");
    for q in &p {
        s += &format!("v {} {} {}\n", q[0], q[1], q[2]);
    }
    s += "vt 0 0\nvn 0 0 1\ng faces\nusemtl a\ns off\n";
    for (i, f) in t.iter().enumerate() {
        if i % 2 == 0 {
            s += &format!("f {}/1/1 {}/1/1 {}/1/1\n", f[0] + 1, f[1] + 1, f[2] + 1);
        } else {
            // Negative (relative) indices.
            let n = p.len() as i64;
            s += &format!(
                "f {} {}//1 {}\n",
                i64::from(f[0]) - n,
                i64::from(f[1]) - n,
                i64::from(f[2]) - n
            );
        }
    }
    s.into_bytes()
}

fn obj_quads() -> Vec<u8> {
    b"v 0 0 0\nv 1 0 0\nv 2 0 0.2\nv 0 1 0\nv 1 1 0.1\nv 2 1 0\nf 1 2 5 4\nf 2 3 6 5\nl 1 2\np 3\n"
        .to_vec()
}

fn ply_ascii() -> Vec<u8> {
    let (p, t) = square();
    let mut s = format!(
        "ply\nformat ascii 1.0\ncomment fuzz seed\nelement vertex {}\nproperty float x\n\
         property float y\nproperty float z\nproperty uchar red\nelement face {}\n\
         property list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\n\
         property int vertex2\nend_header\n",
        p.len(),
        t.len()
    );
    for q in &p {
        s += &format!("{} {} {} 7\n", q[0], q[1], q[2]);
    }
    for f in &t {
        s += &format!("3 {} {} {}\n", f[0], f[1], f[2]);
    }
    s += "0 1\n";
    s.into_bytes()
}

fn ply_binary(big: bool) -> Vec<u8> {
    let (p, t) = square();
    let mut b = format!(
        "ply\nformat {} 1.0\nelement vertex {}\nproperty double x\nproperty double y\n\
         property double z\nproperty short flags\nelement face {}\n\
         property list uchar uint vertex_indices\nend_header\n",
        if big {
            "binary_big_endian"
        } else {
            "binary_little_endian"
        },
        p.len(),
        t.len()
    )
    .into_bytes();
    for q in &p {
        for x in q {
            b.extend(if big {
                x.to_be_bytes()
            } else {
                x.to_le_bytes()
            });
        }
        b.extend([0u8, 1]);
    }
    for f in &t {
        b.push(3);
        for v in f {
            b.extend(if big {
                v.to_be_bytes()
            } else {
                v.to_le_bytes()
            });
        }
    }
    b
}

fn stl_ascii() -> Vec<u8> {
    let (p, t) = square();
    let mut s = String::from("solid square\n");
    for f in &t {
        s += "  facet normal 0 0 1\n    outer loop\n";
        for &v in f {
            let q = p[v as usize];
            s += &format!("      vertex {} {} {}\n", q[0], q[1], q[2]);
        }
        s += "    endloop\n  endfacet\n";
    }
    s += "endsolid square\n";
    s.into_bytes()
}

fn stl_binary() -> Vec<u8> {
    let (p, t) = square();
    let mut b = vec![b' '; 80];
    b[..5].copy_from_slice(b"solid");
    b.extend((t.len() as u32).to_le_bytes());
    for f in &t {
        for x in [0f32, 0.0, 1.0] {
            b.extend(x.to_le_bytes());
        }
        for &v in f {
            for x in p[v as usize] {
                b.extend((x as f32).to_le_bytes());
            }
        }
        b.extend(0u16.to_le_bytes());
    }
    b
}

/// Every seed file.
pub fn seeds() -> Vec<Seed> {
    vec![
        Seed {
            format: MeshFormat::Obj,
            name: "obj",
            bytes: obj(),
        },
        Seed {
            format: MeshFormat::Obj,
            name: "obj-quads",
            bytes: obj_quads(),
        },
        Seed {
            format: MeshFormat::Ply,
            name: "ply-ascii",
            bytes: ply_ascii(),
        },
        Seed {
            format: MeshFormat::Ply,
            name: "ply-le",
            bytes: ply_binary(false),
        },
        Seed {
            format: MeshFormat::Ply,
            name: "ply-be",
            bytes: ply_binary(true),
        },
        Seed {
            format: MeshFormat::Stl,
            name: "stl-ascii",
            bytes: stl_ascii(),
        },
        Seed {
            format: MeshFormat::Stl,
            name: "stl-binary",
            bytes: stl_binary(),
        },
    ]
}
