//! The formats working together as the CLI uses them: files on disk in, grid and picture out.

use springgrid_geometry::{DVec3, NodeMatrix};
use springgrid_io::{
    ColourBy, SvgOptions, View, grid_svg, read_grid, read_surface, write_grid_obj, write_mesh_obj,
};
use springgrid_quality::evaluate;

use crate::files;

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("springgrid-io-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_surface_format_from_disk_gives_the_same_topology() {
    let dir = temp_dir("formats");
    let (p, t) = files::fan3();
    let written = [
        ("fan.obj", files::obj(&p, &t)),
        ("fan.PLY", files::ply_ascii(&p, &t)),
        ("fan-binary.ply", files::ply_binary(&p, &t)),
        ("fan.stl", files::stl_ascii(&p, &t)),
        ("fan-binary.STL", files::stl_binary(&p, &t)),
    ];
    for (name, bytes) in written {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let m = read_surface(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(m.triangles(), t.as_slice(), "{name}");
        assert_eq!(m.boundary_loops().len(), 1, "{name}");
        for (a, b) in m.positions().iter().zip(&p) {
            assert!(a.distance(*b) < 1e-6, "{name}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn flatten_and_grid_outputs_read_back() {
    let dir = temp_dir("outputs");
    let (p, t) = files::fan3();
    let flat: Vec<DVec3> = p.iter().map(|q| DVec3::new(q.x, q.y, 0.0)).collect();
    let mesh_path = dir.join("flat.obj");
    write_mesh_obj(&flat, &t, &mut std::fs::File::create(&mesh_path).unwrap()).unwrap();
    let m = read_surface(&mesh_path).unwrap();
    assert_eq!(m.positions(), flat.as_slice());

    let positions = (0..12)
        .map(|i| DVec3::new((i % 4) as f64 * 0.1, (i / 4) as f64 * 0.1, 0.01 * i as f64))
        .collect();
    let grid = NodeMatrix {
        rows: 3,
        cols: 4,
        periodic: false,
        positions,
    }
    .quad_grid();
    let grid_path = dir.join("grid.obj");
    write_grid_obj(&grid, &mut std::fs::File::create(&grid_path).unwrap()).unwrap();
    let back = read_grid(&grid_path).unwrap();
    assert_eq!(back, grid);
    back.check_invariants().unwrap();

    let report = evaluate(&back);
    let options = SvgOptions::DEFAULT
        .with_view(View::Top)
        .with_colour_by(ColourBy::Fluency)
        .with_title("grid");
    let svg = grid_svg(&back, &report, &options);
    assert_eq!(svg.matches("<polygon").count(), 6);
    assert!(svg.ends_with("</svg>\n"));
    std::fs::remove_dir_all(&dir).unwrap();
}
