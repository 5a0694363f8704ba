//! Quick start: a triangle grid and a quad grid on the built-in doubly curved patch, with
//! their quality. `cargo run --release -p springgrid --example quickstart`
use springgrid::{Example, GridOptions, GridSize, Pattern, generate};

fn main() {
    let mesh = Example::Patch.default_mesh();
    for pattern in [Pattern::M4, Pattern::M1] {
        let options = GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(Example::Patch.default_edge_length()))
            .with_pattern(pattern);
        let result =
            generate(&mesh, &options, &mut |_, _, _| true).expect("the example is a valid patch");
        println!("{pattern}:\n{}", result.quality);
        // Every interior vertex has one valence: no singular vertex in a connected grid.
        assert_eq!(result.quality.singular_vertices, 0);
        assert!(result.quality.q_mean.unwrap() > 0.98);
    }
}
