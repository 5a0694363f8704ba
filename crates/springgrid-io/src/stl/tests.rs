use super::*;
use crate::test_files::{saddle, square, stl_ascii, stl_binary};
use springgrid_geometry::SurfaceError;

fn f32_rounded(p: &[DVec3]) -> Vec<DVec3> {
    p.iter().map(|q| q.as_vec3().as_dvec3()).collect()
}

#[test]
fn ascii_stl_welds_into_the_original_mesh() {
    let (p, t) = saddle(4);
    let m = read_surface_stl(stl_ascii(&p, &t).as_bytes()).unwrap();
    // The square's vertices appear in facet order; welding recovers all of them.
    assert_eq!(m.positions().len(), p.len());
    assert_eq!(m.triangles().len(), t.len());
    assert_eq!(m.boundary_loops().len(), 1);
    for (tri, orig) in m.triangles().iter().zip(&t) {
        for k in 0..3 {
            assert_eq!(m.positions()[tri[k] as usize], p[orig[k] as usize]);
        }
    }
    assert!((m.area() - read_area(&p, &t)).abs() < 1e-12);
}

fn read_area(p: &[DVec3], t: &[[u32; 3]]) -> f64 {
    t.iter()
        .map(|f| {
            springgrid_geometry::triangle_area(p[f[0] as usize], p[f[1] as usize], p[f[2] as usize])
        })
        .sum()
}

#[test]
fn binary_stl_with_solid_header_round_trips() {
    let (p, t) = saddle(3);
    let bytes = stl_binary(&p, &t);
    assert!(bytes.starts_with(b"solid"));
    let m = read_surface_stl(&bytes).unwrap();
    let expected = f32_rounded(&p);
    assert_eq!(m.positions().len(), p.len());
    for (tri, orig) in m.triangles().iter().zip(&t) {
        for k in 0..3 {
            assert_eq!(m.positions()[tri[k] as usize], expected[orig[k] as usize]);
        }
    }
}

#[test]
fn near_coincident_corners_weld() {
    // Nudge one copy of a shared corner by far less than 1e-9 of the diagonal.
    let (p, t) = square(2);
    let mut text = stl_ascii(&p, &t);
    text = text.replacen("vertex 1.0 1.0 0.0", "vertex 1.000000000000001 1.0 0.0", 1);
    let m = read_surface_stl(text.as_bytes()).unwrap();
    assert_eq!(m.positions().len(), 9);
    // A gap far above the tolerance does not weld, and the mesh tears (a non-manifold vertex
    // or a second component), which validation reports.
    let torn = stl_ascii(&p, &t).replacen("vertex 1.0 1.0 0.0", "vertex 1.01 1.0 0.0", 1);
    assert!(matches!(
        read_surface_stl(torn.as_bytes()),
        Err(IoError::Surface(_))
    ));
}

#[test]
fn ascii_errors_name_their_line() {
    let (p, t) = square(1);
    let good = stl_ascii(&p, &t);
    let bad = good.replacen("vertex 1.0 0.0 0.0", "vertex 1.0 zero 0.0", 1);
    let e = read_surface_stl(bad.as_bytes()).unwrap_err();
    assert!(matches!(e, IoError::Parse { line: 5, .. }), "{e:?}");
    let bad = good.replacen("endloop", "endlop", 1);
    let e = read_surface_stl(bad.as_bytes()).unwrap_err();
    assert!(matches!(e, IoError::Parse { line: 7, .. }), "{e:?}");
    let cut: String = good.lines().take(6).map(|l| format!("{l}\n")).collect();
    let e = read_surface_stl(cut.as_bytes()).unwrap_err();
    assert!(e.to_string().contains("truncated"), "{e}");
    let e = read_surface_stl(b"solid x\nendsolid x\n").unwrap_err();
    assert!(matches!(e, IoError::Empty { .. }), "{e:?}");
}

#[test]
fn uppercase_and_polygon_loops() {
    let text = "SOLID quad\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 1 1 0\nVERTEX 0 1 0\n\
                ENDLOOP\nENDFACET\nENDSOLID quad\n";
    let m = read_surface_stl(text.as_bytes()).unwrap();
    assert_eq!(m.triangles(), &[[0, 1, 2], [0, 2, 3]]);
}

#[test]
fn truncated_binary_is_reported() {
    let (p, t) = square(2);
    let b = stl_binary(&p, &t);
    // Without the `solid` header the size mismatch is a binary error.
    let mut cut = b[..b.len() - 10].to_vec();
    cut[..5].copy_from_slice(b"model");
    let e = read_surface_stl(&cut).unwrap_err();
    assert!(
        matches!(e, IoError::Binary { .. }) && e.to_string().contains("truncated"),
        "{e:?}"
    );
    assert!(matches!(
        read_surface_stl(b"tiny"),
        Err(IoError::Binary { .. })
    ));
}

#[test]
fn degenerate_facet_is_a_surface_error() {
    let (p, mut t) = square(1);
    let mut p = p;
    p.push(DVec3::new(2.0, 0.0, 0.0));
    // A facet that names one corner twice (zero area), as sloppy exporters write.
    t.push([1, 4, 1]);
    let e = read_surface_stl(stl_ascii(&p, &t).as_bytes()).unwrap_err();
    assert!(
        matches!(
            e,
            IoError::Surface(SurfaceError::RepeatedVertex { triangle: 2 })
        ),
        "{e:?}"
    );
}
