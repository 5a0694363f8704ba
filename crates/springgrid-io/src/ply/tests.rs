use super::*;
use crate::test_files::{ply_ascii, ply_binary_le, saddle, square};
use springgrid_geometry::SurfaceError;

#[test]
fn ascii_ply_reads_exactly_and_skips_extras() {
    let (p, t) = saddle(3);
    let m = read_surface_ply(ply_ascii(&p, &t).as_bytes()).unwrap();
    assert_eq!(m.positions(), p.as_slice());
    assert_eq!(m.triangles(), t.as_slice());
}

#[test]
fn binary_little_endian_ply_reads_as_f32() {
    let (p, t) = saddle(3);
    let m = read_surface_ply(&ply_binary_le(&p, &t)).unwrap();
    let expected: Vec<DVec3> = p.iter().map(|q| q.as_vec3().as_dvec3()).collect();
    assert_eq!(m.positions(), expected.as_slice());
    assert_eq!(m.triangles(), t.as_slice());
}

#[test]
fn binary_big_endian_and_polygons() {
    // One unit square as a single quad face, doubles, big-endian, ushort count and int indices.
    let mut b = b"ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\n\
property double z\nelement face 1\nproperty list ushort int vertex_index\nend_header\n"
        .to_vec();
    for q in [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0f64],
    ] {
        for x in q {
            b.extend_from_slice(&x.to_be_bytes());
        }
    }
    b.extend_from_slice(&4u16.to_be_bytes());
    for v in 0..4i32 {
        b.extend_from_slice(&v.to_be_bytes());
    }
    let m = read_surface_ply(&b).unwrap();
    assert_eq!(m.triangles(), &[[0, 1, 2], [0, 2, 3]]);
    assert_eq!(m.positions()[2], DVec3::new(1.0, 1.0, 0.0));
}

#[test]
fn truncated_binary_names_the_offset() {
    let (p, t) = square(2);
    let b = ply_binary_le(&p, &t);
    let e = read_surface_ply(&b[..b.len() - 3]).unwrap_err();
    assert!(matches!(e, IoError::Binary { .. }), "{e:?}");
    assert!(e.to_string().contains("truncated"), "{e}");
}

#[test]
fn ascii_errors_name_their_line() {
    let (p, t) = square(1);
    let good = ply_ascii(&p, &t);
    // The header has 14 lines; vertex 3 is on line 18, the first face on line 19.
    let bad = good.replacen("1.0 1.0 0.0 255", "1.0 oops 0.0 255", 1);
    assert_ne!(bad, good);
    let e = read_surface_ply(bad.as_bytes()).unwrap_err();
    assert!(matches!(e, IoError::Parse { line: 18, .. }), "{e:?}");
    let bad = good.replacen("3 0 1 3", "3 0 1 9", 1);
    let e = read_surface_ply(bad.as_bytes()).unwrap_err();
    assert!(matches!(e, IoError::Parse { line: 19, .. }), "{e:?}");
    assert!(e.to_string().contains("vertex 9"), "{e}");
    let bad = good.replacen("3 0 1 3", "3 0 1 1", 1);
    assert!(
        read_surface_ply(bad.as_bytes())
            .unwrap_err()
            .to_string()
            .contains("twice")
    );
    let bad = good.replacen("3 0 1 3", "2 0 1", 1);
    assert!(
        read_surface_ply(bad.as_bytes())
            .unwrap_err()
            .to_string()
            .contains("three")
    );
}

#[test]
fn header_errors() {
    let cases: [(&str, &str); 6] = [
        ("plx\n", "not a PLY"),
        ("ply\nformat ascii 1.0\nelement vertex 3\n", "end_header"),
        ("ply\nformat utf16 1.0\nend_header\n", "unknown PLY format"),
        (
            "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
            "must follow",
        ),
        (
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
            "unknown PLY type",
        ),
        (
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
            "`z`",
        ),
    ];
    for (text, words) in cases {
        let e = read_surface_ply(text.as_bytes()).unwrap_err();
        assert!(e.to_string().contains(words), "{text:?}: {e}");
    }
}

#[test]
fn no_faces_is_empty_and_nan_is_a_surface_error() {
    let text = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n";
    assert!(matches!(
        read_surface_ply(text.as_bytes()),
        Err(IoError::Empty { .. })
    ));
    let (p, t) = square(1);
    let bad = ply_ascii(&p, &t).replacen("1.0 0.0 0.0 255", "nan 0.0 0.0 255", 1);
    let e = read_surface_ply(bad.as_bytes()).unwrap_err();
    assert!(
        matches!(
            e,
            IoError::Surface(SurfaceError::NonFiniteCoordinate { vertex: 1 })
        ),
        "{e:?}"
    );
}

#[test]
fn huge_declared_counts_fail_without_allocating() {
    let text = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n\
                property float y\nproperty float z\nelement face 4000000000\nproperty list uint uint vertex_indices\nend_header\n";
    let e = read_surface_ply(text.as_bytes()).unwrap_err();
    // Refused from the header, naming the cap and the option that raises it.
    assert!(matches!(e, IoError::TooLarge { .. }), "{e:?}");
    assert!(
        e.to_string().contains("declares 4000000000 vertices")
            && e.to_string().contains("--max-input-elements"),
        "{e}"
    );
    // Under the cap, the missing data is a truncation.
    let text = text.replace("4000000000", "4000000");
    let e = read_surface_ply(text.as_bytes()).unwrap_err();
    assert!(matches!(e, IoError::Binary { .. }), "{e:?}");
}
