//! Small named files in every format, built in place.

use std::fmt::Write;

use springgrid_geometry::DVec3;

/// `fan3`: three triangles around one interior vertex (0), a disc with one boundary loop.
pub fn fan3() -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let p = vec![
        DVec3::new(0.0, 0.0, 0.2),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(0.1, 0.9, 0.05),
        DVec3::new(-0.8, -0.5, 0.0),
    ];
    (p, vec![[0, 1, 2], [0, 2, 3], [0, 3, 1]])
}

pub fn obj(p: &[DVec3], t: &[[u32; 3]]) -> Vec<u8> {
    let mut s = String::from("# fan\no fan\n");
    for q in p {
        let _ = writeln!(s, "v {:?} {:?} {:?}", q.x, q.y, q.z);
    }
    s.push_str("vt 0 0\nvn 0 0 1\n");
    for f in t {
        let _ = writeln!(
            s,
            "f {}/1/1 {}//1 -{}",
            f[0] + 1,
            f[1] + 1,
            p.len() as u32 - f[2]
        );
    }
    s.push_str("l 1 2 3\np 4\n");
    s.into_bytes()
}

pub fn ply_ascii(p: &[DVec3], t: &[[u32; 3]]) -> Vec<u8> {
    let mut s = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         element face {}\nproperty list uchar int vertex_indices\nend_header\n",
        p.len(),
        t.len()
    );
    for q in p {
        let _ = writeln!(s, "{} {} {}", q.x, q.y, q.z);
    }
    for f in t {
        let _ = writeln!(s, "3 {} {} {}", f[0], f[1], f[2]);
    }
    s.into_bytes()
}

pub fn ply_binary(p: &[DVec3], t: &[[u32; 3]]) -> Vec<u8> {
    let mut b = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty double x\nproperty double y\n\
         property double z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        p.len(),
        t.len()
    )
    .into_bytes();
    for q in p {
        for x in [q.x, q.y, q.z] {
            b.extend_from_slice(&x.to_le_bytes());
        }
    }
    for f in t {
        b.push(3);
        for &v in f {
            b.extend_from_slice(&(v as i32).to_le_bytes());
        }
    }
    b
}

pub fn stl_ascii(p: &[DVec3], t: &[[u32; 3]]) -> Vec<u8> {
    let mut s = String::from("solid fan\n");
    for f in t {
        s.push_str("facet normal 0 0 1\nouter loop\n");
        for &v in f {
            let q = p[v as usize];
            let _ = writeln!(s, "vertex {} {} {}", q.x, q.y, q.z);
        }
        s.push_str("endloop\nendfacet\n");
    }
    s.push_str("endsolid fan\n");
    s.into_bytes()
}

pub fn stl_binary(p: &[DVec3], t: &[[u32; 3]]) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&(t.len() as u32).to_le_bytes());
    for f in t {
        b.extend_from_slice(&[0u8; 12]);
        for &v in f {
            let q = p[v as usize];
            for x in [q.x, q.y, q.z] {
                b.extend_from_slice(&(x as f32).to_le_bytes());
            }
        }
        b.extend_from_slice(&[0u8; 2]);
    }
    b
}
