use super::*;
use crate::MeshFormat;
use crate::surface::read_surface_from_str;
use crate::test_files::{obj, saddle, square};
use springgrid_geometry::{SurfaceError, SurfaceMesh};

fn surface(text: &str) -> Result<SurfaceMesh, IoError> {
    read_surface_from_str(text, MeshFormat::Obj)
}

fn parse_line(e: IoError) -> usize {
    match e {
        IoError::Parse { line, .. } => line,
        other => panic!("expected a parse error, got {other:?}"),
    }
}

const QUAD_VERTICES: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

#[test]
fn every_face_form_reads_alike() {
    for face in [
        "f 1 2 3 4",
        "f 1/1 2/2 3/3 4/4",
        "f 1//1 2//2 3//3 4//4",
        "f 1/1/1 2/2/2 3/3/3 4/4/4",
        "f -4 -3 -2 -1",
    ] {
        let text = format!("{QUAD_VERTICES}vt 0 0\nvn 0 0 1\n{face}\n");
        let m = surface(&text).unwrap_or_else(|e| panic!("{face}: {e}"));
        assert_eq!(m.triangles(), &[[0, 1, 2], [0, 2, 3]], "{face}");
        assert_eq!(m.positions()[2], DVec3::new(1.0, 1.0, 0.0));
    }
}

#[test]
fn negative_indices_count_back_from_the_statement() {
    // The second face's -3 -2 -1 refer to vertices 3, 4, 5, defined after the first face.
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nf -3 -2 -1\nv 0 1 0\nv 0.5 1.5 0\nf 1 -3 -2\nf 4 3 -1\n";
    let m = surface(text).unwrap();
    assert_eq!(m.triangles(), &[[0, 1, 2], [0, 2, 3], [3, 2, 4]]);
    let e = surface("v 0 0 0\nv 1 0 0\nf -1 -2 -3\n").unwrap_err();
    assert_eq!(parse_line(e), 3);
}

#[test]
fn polygons_become_fans() {
    // A regular hexagon: one face, four triangles fanned from its first corner.
    let mut text = String::new();
    for k in 0..6 {
        let a = std::f64::consts::PI / 3.0 * k as f64;
        text.push_str(&format!("v {} {} 0\n", a.cos(), a.sin()));
    }
    text.push_str("f 1 2 3 4 5 6\n");
    let m = surface(&text).unwrap();
    assert_eq!(m.triangles(), &[[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]]);
    assert!((m.area() - 1.5 * 3f64.sqrt()).abs() < 1e-12);
}

#[test]
fn comments_ignored_statements_and_continuations() {
    let text = "# a roof\n\
                mtllib roof.mtl\no roof\ng shell\ns 1\nusemtl steel\n\
                v 0 0 0 # origin\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\n\
                v 0 1 \\\n  0\n\
                f 1 2 \\\n3 4\n\
                l 1 3\np 2\n";
    let m = surface(text).unwrap();
    assert_eq!(m.positions().len(), 4);
    assert_eq!(m.positions()[3], DVec3::Y);
    assert_eq!(m.triangles().len(), 2);
    // A statement's error names its first line, even when continued.
    let e = surface("v 0 0 0\nv 1 \\\n x 0\n").unwrap_err();
    assert_eq!(parse_line(e), 2);
}

#[test]
fn malformed_lines_name_their_line() {
    let cases = [
        ("v 0 0 0\nv 1 0\n", 2, "three coordinates"),
        ("v 0 0 0\nv 1 a 0\n", 2, "not a number"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", 4, "at least three"),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 x 3\n",
            5,
            "not a vertex reference",
        ),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2/3/4/5 3\n",
            4,
            "not a vertex reference",
        ),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, "start at 1"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\n", 4, "twice"),
        ("v 0 0 0\nbogus 1 2 3\n", 2, "unknown OBJ statement"),
        (
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n",
            4,
            "too large",
        ),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1\n", 4, "at least two"),
    ];
    for (text, line, words) in cases {
        let e = surface(text).unwrap_err();
        let message = e.to_string();
        assert!(message.contains(words), "{text:?}: {message}");
        assert_eq!(parse_line(e), line, "{text:?}");
    }
}

#[test]
fn out_of_range_index_names_the_face_line() {
    let text = format!("{QUAD_VERTICES}f 1 2 3\nf 1 3 5\n");
    let e = surface(&text).unwrap_err();
    assert!(
        e.to_string().contains("vertex 5") && e.to_string().contains("only 4"),
        "{e}"
    );
    assert_eq!(parse_line(e), 6);
}

#[test]
fn nan_coordinate_is_a_surface_error() {
    let e = surface("v 0 0 0\nv 1 NaN 0\nv 0 1 0\nf 1 2 3\n").unwrap_err();
    assert!(
        matches!(
            e,
            IoError::Surface(SurfaceError::NonFiniteCoordinate { vertex: 1 })
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("NaN"));
}

#[test]
fn non_manifold_mesh_is_a_surface_error() {
    // Three triangles on the edge 1-2.
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0.5 0.5 1\nf 1 2 3\nf 2 4 3\nf 2 3 5\n";
    let e = surface(text).unwrap_err();
    assert!(
        matches!(
            e,
            IoError::Surface(SurfaceError::NonManifoldEdge {
                a: 1,
                b: 2,
                triangles: 3
            })
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("non-manifold"));
}

#[test]
fn unused_vertices_keep_file_numbers_in_errors() {
    // File vertex 0 is an unused stray point; the non-manifold edge is between file vertices
    // 2 and 3 (1 and 2 once the stray point is dropped).
    let text =
        "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0.5 0.5 1\nf 2 3 4\nf 3 5 4\nf 3 4 6\n";
    let e = surface(text).unwrap_err();
    assert!(
        matches!(
            e,
            IoError::Surface(SurfaceError::NonManifoldEdge {
                a: 2,
                b: 3,
                triangles: 3
            })
        ),
        "{e:?}"
    );
}

#[test]
fn empty_file_is_empty() {
    assert!(matches!(
        surface("# nothing\n"),
        Err(IoError::Empty { what: "faces", .. })
    ));
    assert!(matches!(surface(QUAD_VERTICES), Err(IoError::Empty { .. })));
    assert!(matches!(
        read_grid_from_str(QUAD_VERTICES),
        Err(IoError::Empty { what: "cells", .. })
    ));
    assert!(matches!(
        read_polylines_obj_from_str(QUAD_VERTICES),
        Err(IoError::Empty {
            what: "polylines",
            ..
        })
    ));
    assert!(matches!(
        read_points_obj_from_str("f 1 2 3\n"),
        Err(IoError::Empty { what: "points", .. })
    ));
    assert!(matches!(
        read_points_obj_from_str(""),
        Err(IoError::Empty { what: "points", .. })
    ));
}

#[test]
fn mesh_from_written_obj() {
    let (p, t) = saddle(4);
    let m = surface(&obj(&p, &t)).unwrap();
    assert_eq!(m.positions(), p.as_slice());
    assert_eq!(m.triangles(), t.as_slice());
}

fn mixed_grid() -> Grid {
    // Two quads and two triangles over awkward coordinates.
    let nodes = vec![
        DVec3::new(0.1, 0.2, 0.3),
        DVec3::new(1.0 / 3.0, -0.0, 1e-300),
        DVec3::new(2.0f64.sqrt(), 0.7, -1e300),
        DVec3::new(0.0, 1.1, std::f64::consts::PI),
        DVec3::new(1.0 / 3.0, 1.0, 5e-324),
        DVec3::new(1.5, 1.7, 0.0),
        DVec3::new(0.9, 2.3, 123_456_789.123_456_79),
    ];
    let cells = vec![
        Cell::Quad([0, 1, 4, 3]),
        Cell::Quad([1, 2, 5, 4]),
        Cell::Tri([3, 4, 6]),
        Cell::Tri([4, 5, 6]),
    ];
    Grid { nodes, cells }
}

#[test]
fn grid_round_trip_is_bit_exact() {
    let grid = mixed_grid();
    grid.check_invariants().unwrap();
    let mut out = Vec::new();
    write_grid_obj(&grid, &mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    assert!(
        text.starts_with("# springgrid grid: 7 nodes, 4 cells (2 triangles, 2 quadrilaterals)"),
        "{text}"
    );
    let back = read_grid_from_str(&text).unwrap();
    assert_eq!(back, grid);
    for (a, b) in back.nodes.iter().zip(&grid.nodes) {
        for k in 0..3 {
            assert_eq!(a[k].to_bits(), b[k].to_bits());
        }
    }
    back.check_invariants().unwrap();
}

#[test]
fn grid_cells_keep_their_size_and_reject_pentagons() {
    let text = format!("{QUAD_VERTICES}v 2 0 0\nf 1 2 3 4\nf 2 5 3\nl 1 5\n");
    let g = read_grid_from_str(&text).unwrap();
    assert_eq!(
        g.cells,
        vec![Cell::Quad([0, 1, 2, 3]), Cell::Tri([1, 4, 2])]
    );
    let text = format!("{QUAD_VERTICES}v 2 0 0\nf 1 2 3\nf 1 2 5 3 4\n");
    let e = read_grid_from_str(&text).unwrap_err();
    assert!(
        e.to_string().contains("five") || e.to_string().contains("has 5"),
        "{e}"
    );
    assert_eq!(parse_line(e), 7);
    let e = read_grid_from_str("v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n").unwrap_err();
    assert_eq!(parse_line(e), 2);
    let e = read_grid_from_str(&format!("{QUAD_VERTICES}f 1 2 3 9\n")).unwrap_err();
    assert_eq!(parse_line(e), 5);
}

#[test]
fn polylines_and_points() {
    let text = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nl 1 2 3\nl 3/1 -1\np 4 1\n";
    let lines = read_polylines_obj_from_str(text).unwrap();
    assert_eq!(
        lines,
        vec![
            vec![DVec3::ZERO, DVec3::X, DVec3::new(2.0, 0.0, 0.0)],
            vec![DVec3::new(2.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 0.0)]
        ]
    );
    assert_eq!(
        read_points_obj_from_str(text).unwrap(),
        vec![DVec3::new(2.0, 1.0, 0.0), DVec3::ZERO]
    );
    // Without `p`, every vertex is a point.
    assert_eq!(
        read_points_obj_from_str("v 1 2 3\nv 4 5 6\n").unwrap(),
        vec![DVec3::new(1.0, 2.0, 3.0), DVec3::new(4.0, 5.0, 6.0)]
    );
    let e = read_polylines_obj_from_str("v 0 0 0\nl 1 2\n").unwrap_err();
    assert_eq!(parse_line(e), 2);
}

#[test]
fn mesh_writer_round_trips_and_checks_first() {
    let (p, t) = square(2);
    let flat: Vec<DVec3> = p
        .iter()
        .map(|q| DVec3::new(q.x * 0.3, q.y * 0.7, 0.0))
        .collect();
    let mut out = Vec::new();
    write_mesh_obj(&flat, &t, &mut out).unwrap();
    let m = surface(std::str::from_utf8(&out).unwrap()).unwrap();
    assert_eq!(m.positions(), flat.as_slice());
    assert_eq!(m.triangles(), t.as_slice());
    let mut out = Vec::new();
    let e = write_mesh_obj(&flat, &[[0, 1, 99]], &mut out).unwrap_err();
    assert_eq!(e.kind(), io::ErrorKind::InvalidInput);
    assert!(out.is_empty(), "nothing is written on bad input");
    let mut grid = mixed_grid();
    grid.cells.push(Cell::Tri([0, 1, 70]));
    assert!(write_grid_obj(&grid, &mut out).is_err());
    assert!(out.is_empty());
}

#[test]
fn file_readers_name_the_file() {
    let dir = std::env::temp_dir().join(format!("springgrid-io-obj-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.obj");
    std::fs::write(&path, "v 0 0 0\nv 1 0\n").unwrap();
    let e = read_grid(&path).unwrap_err();
    assert!(
        e.to_string()
            .starts_with(&format!("{}: line 2:", path.display())),
        "{e}"
    );
    let e = crate::read_surface(&path).unwrap_err();
    assert_eq!(e.path(), Some(path.as_path()));
    let good = dir.join("grid.obj");
    let grid = mixed_grid();
    let mut f = std::fs::File::create(&good).unwrap();
    write_grid_obj(&grid, &mut f).unwrap();
    drop(f);
    assert_eq!(read_grid(&good).unwrap(), grid);
    assert!(matches!(
        read_grid(&dir.join("grid.ply")),
        Err(IoError::UnsupportedFormat { .. })
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}
