//! Named test meshes and writers for the formats springgrid only reads (STL, PLY), so tests
//! can build their files in place.

use std::fmt::Write;

use springgrid_geometry::DVec3;

/// An `n x n` square of unit squares in the plane `z = 0`, each split along its diagonal:
/// `(n+1)²` vertices, `2n²` counter-clockwise triangles, one boundary loop.
pub fn square(n: usize) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut p = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            p.push(DVec3::new(i as f64, j as f64, 0.0));
        }
    }
    let w = (n + 1) as u32;
    let mut t = Vec::new();
    for j in 0..n as u32 {
        for i in 0..n as u32 {
            let a = j * w + i;
            t.push([a, a + 1, a + w + 1]);
            t.push([a, a + w + 1, a + w]);
        }
    }
    (p, t)
}

/// [`square`] lifted onto the saddle `z = 0.1 (x - n/2)(y - n/2)`, with coordinates that are
/// not exact in binary (`0.1` steps), so round trips test full precision.
pub fn saddle(n: usize) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let (p, t) = square(n);
    let h = n as f64 / 2.0;
    let p = p
        .into_iter()
        .map(|q| DVec3::new(q.x * 0.1, q.y * 0.1, 0.1 * (q.x - h) * (q.y - h)))
        .collect();
    (p, t)
}

/// OBJ text of a triangle mesh.
pub fn obj(p: &[DVec3], t: &[[u32; 3]]) -> String {
    let mut s = String::new();
    for q in p {
        let _ = writeln!(s, "v {:?} {:?} {:?}", q.x, q.y, q.z);
    }
    for f in t {
        let _ = writeln!(s, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    s
}

/// ASCII STL of a triangle mesh (normals zero, as many exporters leave them).
pub fn stl_ascii(p: &[DVec3], t: &[[u32; 3]]) -> String {
    let mut s = String::from("solid test\n");
    for f in t {
        s.push_str("  facet normal 0 0 0\n    outer loop\n");
        for &v in f {
            let q = p[v as usize];
            let _ = writeln!(s, "      vertex {:?} {:?} {:?}", q.x, q.y, q.z);
        }
        s.push_str("    endloop\n  endfacet\n");
    }
    s.push_str("endsolid test\n");
    s
}

/// Binary STL of a triangle mesh; the header begins with `solid` to defeat naive detection.
pub fn stl_binary(p: &[DVec3], t: &[[u32; 3]]) -> Vec<u8> {
    let mut b = vec![b' '; 80];
    b[..5].copy_from_slice(b"solid");
    b.extend_from_slice(&(t.len() as u32).to_le_bytes());
    for f in t {
        for _ in 0..3 {
            b.extend_from_slice(&0f32.to_le_bytes());
        }
        for &v in f {
            let q = p[v as usize];
            for x in [q.x, q.y, q.z] {
                b.extend_from_slice(&(x as f32).to_le_bytes());
            }
        }
        b.extend_from_slice(&0u16.to_le_bytes());
    }
    b
}

/// ASCII PLY of a triangle mesh, with an extra vertex property and an extra element to skip.
pub fn ply_ascii(p: &[DVec3], t: &[[u32; 3]]) -> String {
    let mut s = format!(
        "ply\nformat ascii 1.0\ncomment made by springgrid tests\nelement vertex {}\n\
         property double x\nproperty double y\nproperty double z\nproperty uchar red\n\
         element face {}\nproperty list uchar int vertex_indices\nelement edge 1\n\
         property int vertex1\nproperty int vertex2\nend_header\n",
        p.len(),
        t.len()
    );
    for q in p {
        let _ = writeln!(s, "{:?} {:?} {:?} 255", q.x, q.y, q.z);
    }
    for f in t {
        let _ = writeln!(s, "3 {} {} {}", f[0], f[1], f[2]);
    }
    s.push_str("0 1\n");
    s
}

/// Binary little-endian PLY of a triangle mesh: float positions (after an int id), face
/// lists with a uchar count and uint indices.
pub fn ply_binary_le(p: &[DVec3], t: &[[u32; 3]]) -> Vec<u8> {
    let mut b = format!(
        "ply\r\nformat binary_little_endian 1.0\r\nelement vertex {}\r\nproperty int id\r\n\
         property float x\r\nproperty float y\r\nproperty float z\r\nelement face {}\r\n\
         property list uchar uint vertex_indices\r\nend_header\r\n",
        p.len(),
        t.len()
    )
    .into_bytes();
    for (i, q) in p.iter().enumerate() {
        b.extend_from_slice(&(i as i32).to_le_bytes());
        for x in [q.x, q.y, q.z] {
            b.extend_from_slice(&(x as f32).to_le_bytes());
        }
    }
    for f in t {
        b.push(3);
        for &v in f {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
    b
}
