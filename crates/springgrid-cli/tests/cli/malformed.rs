//! The malformed-mesh corpus (`tests/malformed/`, written by its `make.py`): every file is
//! refused by `springgrid generate` with exit status 2 and a message that names the problem
//! and the fix, each file with its own expected text.

use std::path::Path;

use super::{bin, run, temp_dir, text};

/// File -> (what the message must name, how it says to fix it).
const CORPUS: &[(&str, &str, &str)] = &[
    // OBJ
    (
        "obj-nonmanifold-edge.obj",
        "edge between vertices 0 and 4 is non-manifold (shared by 3 triangles)",
        "at most two triangles",
    ),
    (
        "obj-nonmanifold-vertex.obj",
        "vertex 4 is non-manifold (two boundary loops touch there)",
        "split or weld",
    ),
    (
        "obj-inconsistent-orientation.obj",
        "edge 0-4 are oriented inconsistently",
        "unify the mesh normals",
    ),
    (
        "obj-degenerate-triangle.obj",
        "triangle 0 is degenerate",
        "remesh the surface",
    ),
    (
        "obj-repeated-vertex.obj",
        "line 18: this face names vertex 2 twice",
        "remove the face or weld",
    ),
    (
        "obj-nan-coordinate.obj",
        "vertex 4 has a NaN or infinite coordinate",
        "fix or remove that vertex",
    ),
    (
        "obj-inf-coordinate.obj",
        "vertex 2 has a NaN or infinite coordinate",
        "fix or remove that vertex",
    ),
    (
        "obj-index-out-of-range.obj",
        "line 18: this element names vertex 99, but the file has only 9 vertices",
        "count from 1",
    ),
    (
        "obj-index-zero.obj",
        "line 18: vertex index 0 does not exist",
        "indices start at 1",
    ),
    (
        "obj-relative-index-before-first.obj",
        "line 4: the relative index -4 reaches before the first vertex",
        "count back from the last `v`",
    ),
    (
        "obj-index-too-large.obj",
        "vertex index 99999999999 is too large",
        "check the index",
    ),
    (
        "obj-two-components.obj",
        "has 2 separate components",
        "one connected surface at a time",
    ),
    (
        "obj-closed.obj",
        "closed (it has no boundary loop)",
        "needs an open surface",
    ),
    (
        "obj-no-faces.obj",
        "the file has no faces",
        "export the surface as a triangle or polygon mesh",
    ),
    (
        "obj-only-polylines.obj",
        "the file has no faces",
        "not as points or curves",
    ),
    (
        "obj-empty.obj",
        "obj-empty.obj: the file has no faces",
        "export the surface",
    ),
    (
        "obj-text-garbage.obj",
        "line 1: unknown OBJ statement `Dear`",
        "is this really an OBJ file?",
    ),
    (
        "obj-binary-garbage.obj",
        "line 1: unknown OBJ statement",
        "is this really an OBJ file?",
    ),
    (
        "obj-vertex-two-coordinates.obj",
        "line 1: a vertex needs three coordinates",
        "`v x y z`",
    ),
    (
        "obj-vertex-not-a-number.obj",
        "line 2: `O` is not a number",
        "write a vertex as `v x y z`",
    ),
    (
        "obj-face-two-vertices.obj",
        "line 4: a face needs at least three vertices, but this one has 2",
        "give it all its corners",
    ),
    (
        "obj-bad-vertex-reference.obj",
        "`1/1/1/1` is not a vertex reference",
        "write `i`, `i/j`, `i//k` or `i/j/k`",
    ),
    (
        "obj-unfinished-continuation.obj",
        "line 4: a face needs at least three vertices",
        "remove the face",
    ),
    (
        "obj-nul-bytes.obj",
        "unknown OBJ statement `\\0\\0",
        "is this really an OBJ file?",
    ),
    // PLY, ASCII and header
    (
        "ply-not-a-ply.ply",
        "line 1: a PLY file starts with the line `ply`",
        "this is not a PLY file",
    ),
    (
        "ply-no-format.ply",
        "the PLY header has no `format` line",
        "add `format ascii 1.0`",
    ),
    (
        "ply-unknown-format.ply",
        "line 2: unknown PLY format",
        "expected `format ascii 1.0`",
    ),
    (
        "ply-no-end-header.ply",
        "no `end_header` line",
        "the file is truncated",
    ),
    (
        "ply-count-not-a-number.ply",
        "line 3: the element count `three` is not a whole number",
        "`element <name> <count>`",
    ),
    (
        "ply-unknown-type.ply",
        "line 4: unknown PLY type `float128`",
        "use char, uchar, short",
    ),
    (
        "ply-no-z.ply",
        "the vertex element has no scalar `z` property",
        "give x, y and z",
    ),
    (
        "ply-no-face-list.ply",
        "the face element has no `vertex_indices` list property",
        "`property list uchar int vertex_indices`",
    ),
    (
        "ply-float-list-count.ply",
        "a list's count type must be an integer type",
        "`property list uchar int vertex_indices`",
    ),
    (
        "ply-ascii-truncated.ply",
        "line 24: the file ends while reading vertex_indices",
        "the PLY is truncated",
    ),
    (
        "ply-ascii-index-out-of-range.ply",
        "face 7 names vertex 42, but the file has 9 vertices",
        "count from 0",
    ),
    (
        "ply-ascii-negative-index.ply",
        "face 7 names vertex -1",
        "count from 0",
    ),
    (
        "ply-ascii-nan-coordinate.ply",
        "vertex 4 has a NaN or infinite coordinate",
        "fix or remove that vertex",
    ),
    (
        "ply-ascii-face-two-vertices.ply",
        "face 7 has 2 vertices",
        "give it all its corners",
    ),
    (
        "ply-ascii-repeated-vertex.ply",
        "face 7 names vertex 1 twice",
        "remove the face or weld",
    ),
    (
        "ply-ascii-not-a-number.ply",
        "line 11: `O` is not a number (y)",
        "does not match the header",
    ),
    (
        "ply-ascii-huge-declared-count.ply",
        "declares 4000000000 vertices, above the cap of 10000000",
        "--max-input-elements",
    ),
    (
        "ply-ascii-nonmanifold-edge.ply",
        "is non-manifold (shared by 3 triangles)",
        "at most two triangles",
    ),
    (
        "ply-ascii-closed.ply",
        "closed (it has no boundary loop)",
        "needs an open surface",
    ),
    (
        "ply-ascii-no-faces.ply",
        "the file has no faces",
        "export the surface",
    ),
    (
        "ply-empty.ply",
        "no `end_header` line",
        "the file is truncated",
    ),
    // PLY, binary
    (
        "ply-binary-truncated.ply",
        "byte 373: the file ends while reading vertex_indices",
        "the binary PLY is truncated",
    ),
    (
        "ply-binary-index-out-of-range.ply",
        "byte 377: face 7 names vertex 1000",
        "count from 0",
    ),
    (
        "ply-binary-big-endian-nan.ply",
        "vertex 4 has a NaN or infinite coordinate",
        "fix or remove that vertex",
    ),
    (
        "ply-binary-huge-declared-faces.ply",
        "declares 4000000000 faces, above the cap",
        "--max-input-elements",
    ),
    (
        "ply-binary-two-components.ply",
        "has 2 separate components",
        "one connected surface",
    ),
    (
        "ply-binary-inconsistent-orientation.ply",
        "oriented inconsistently",
        "unify the mesh normals",
    ),
    // STL, ASCII
    (
        "stl-ascii-truncated.stl",
        "line 54: a corner is `vertex x y z`, but this one has 1 numbers",
        "is the file truncated?",
    ),
    (
        "stl-ascii-bad-keyword.stl",
        "line 3: expected `outer loop` or `endfacet`, found `inner`",
        "the ASCII STL is malformed",
    ),
    (
        "stl-ascii-two-corners.stl",
        "line 6: a facet needs three corners, but this one has 2",
        "remove the facet",
    ),
    (
        "stl-ascii-not-a-number.stl",
        "line 4: `zero` is not a number",
        "`vertex x y z`",
    ),
    (
        "stl-ascii-degenerate-triangle.stl",
        "triangle 0 is degenerate",
        "remesh the surface",
    ),
    (
        "stl-ascii-nan-coordinate.stl",
        "vertex 2 has a NaN or infinite coordinate",
        "fix or remove that vertex",
    ),
    (
        "stl-ascii-empty-solid.stl",
        "the file has no faces",
        "export the surface",
    ),
    (
        "stl-ascii-closed.stl",
        "closed (it has no boundary loop)",
        "needs an open surface",
    ),
    (
        "stl-ascii-nonmanifold-edge.stl",
        "non-manifold (shared by 3 triangles)",
        "at most two triangles",
    ),
    (
        "stl-ascii-two-components.stl",
        "has 2 separate components",
        "one connected surface",
    ),
    // STL, binary
    (
        "stl-binary-truncated.stl",
        "declares 8 triangles (484 bytes), but the file has only 464 bytes",
        "it is truncated",
    ),
    (
        "stl-binary-short-header.stl",
        "84-byte header, but the file has only 40 bytes",
        "truncated, or not an STL file",
    ),
    (
        "stl-binary-huge-declared-count.stl",
        "declares 4000000000 triangles, above the cap",
        "--max-input-elements",
    ),
    (
        "stl-binary-nan-coordinate.stl",
        "vertex 2 has a NaN or infinite coordinate",
        "fix or remove that vertex",
    ),
    (
        "stl-binary-no-triangles.stl",
        "the file has no faces",
        "export the surface",
    ),
    (
        "stl-binary-inconsistent-orientation.stl",
        "oriented inconsistently",
        "unify the mesh normals",
    ),
    (
        "stl-binary-degenerate-triangle.stl",
        "triangle 0 is degenerate",
        "remesh the surface",
    ),
    (
        "stl-empty.stl",
        "the file has only 0 bytes",
        "truncated, or not an STL file",
    ),
    // Names and kinds of path
    (
        "mesh-without-extension",
        "the file has no extension",
        "name it .obj, .ply or .stl",
    ),
    (
        "roof.dxf",
        "`.dxf` files are not supported",
        "export the surface as OBJ",
    ),
    (
        "a-directory.obj",
        "a-directory.obj is a directory, not a mesh file",
        "give the path of an .obj",
    ),
];

fn corpus_dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/malformed"))
}

#[test]
fn every_corpus_file_is_refused_naming_problem_and_fix() {
    let out = temp_dir("malformed");
    let mut failures = Vec::new();
    for (name, problem, fix) in CORPUS {
        let path = corpus_dir().join(name);
        assert!(
            path.exists(),
            "{name} missing: run make.py in tests/malformed"
        );
        let o = run(bin()
            .args(["generate", "-q"])
            .arg(&path)
            .arg("--out")
            .arg(&out));
        let t = text(&o);
        if o.status.code() != Some(2) {
            failures.push(format!("{name}: status {:?}: {t}", o.status.code()));
        }
        for needle in [problem, fix] {
            if !t.contains(needle) {
                failures.push(format!("{name}: '{}' lacks '{needle}'", t.trim()));
            }
        }
        // The file is named, and nothing is written.
        let stem = name.trim_end_matches(".obj");
        if !t.contains(stem) {
            failures.push(format!("{name}: the message does not name the file: {t}"));
        }
        if out.join("grid.obj").exists() {
            failures.push(format!("{name}: a grid was written"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_corpus_table_covers_every_file() {
    let mut files: Vec<String> = std::fs::read_dir(corpus_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "make.py")
        .collect();
    files.sort();
    let mut listed: Vec<String> = CORPUS.iter().map(|c| c.0.to_string()).collect();
    listed.sort();
    assert_eq!(files, listed);
    assert!(CORPUS.len() >= 40);
    // Each file has its own expected text.
    let mut problems: Vec<(&str, &str)> = CORPUS.iter().map(|c| (c.1, c.2)).collect();
    problems.sort();
    let n = problems.len();
    problems.dedup();
    assert!(
        problems.len() * 10 >= n * 7,
        "too many files share one expectation"
    );
}
