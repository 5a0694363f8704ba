//! Readers stream their input and refuse it at a cap, in bounded memory and time: endless
//! generated streams (the `/dev/zero` case and its relatives) through the reader API, with
//! the bytes each one consumed counted.

use std::io::Read;
use std::time::Instant;

use springgrid_io::{IoError, MeshFormat, ReadLimits, read_surface_from_reader};

/// An endless repetition of `unit`, counting the bytes handed out.
struct Cycle {
    unit: Vec<u8>,
    at: usize,
    given: u64,
}

impl Cycle {
    fn new(unit: &[u8]) -> Self {
        Self {
            unit: unit.to_vec(),
            at: 0,
            given: 0,
        }
    }
}

impl Read for Cycle {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        for b in buf.iter_mut() {
            *b = self.unit[self.at];
            self.at = (self.at + 1) % self.unit.len();
        }
        self.given += buf.len() as u64;
        Ok(buf.len())
    }
}

/// Reads `unit` repeated forever as `format`; the error and the bytes consumed.
fn endless(unit: &[u8], format: MeshFormat, limits: &ReadLimits) -> (IoError, u64) {
    let mut source = Cycle::new(unit);
    let start = Instant::now();
    let e = read_surface_from_reader(&mut source, format, limits).unwrap_err();
    assert!(
        start.elapsed().as_secs_f64() < 20.0,
        "took {:?}",
        start.elapsed()
    );
    (e, source.given)
}

#[test]
fn dev_zero_is_refused_at_once_in_every_format() {
    for format in [MeshFormat::Obj, MeshFormat::Ply] {
        let (e, given) = endless(&[0], format, &ReadLimits::DEFAULT);
        assert!(e.to_string().contains("longer than"), "{format:?}: {e}");
        assert!(given < 4 << 20, "{format:?} read {given} bytes");
    }
    // Zeros as STL: a binary header declaring no triangle.
    let (e, given) = endless(&[0], MeshFormat::Stl, &ReadLimits::DEFAULT);
    assert!(e.to_string().contains("no faces"), "{e}");
    assert!(given < 4 << 20, "read {given} bytes");
    // The same through std::io::repeat, which counts nothing but must stop too.
    let e = read_surface_from_reader(std::io::repeat(0), MeshFormat::Obj, &ReadLimits::DEFAULT)
        .unwrap_err();
    assert!(e.to_string().contains("longer than"), "{e}");
}

#[test]
fn endless_vertices_and_faces_stop_at_the_element_cap() {
    let limits = ReadLimits::DEFAULT.with_max_elements(10_000);
    let (e, given) = endless(b"v 0 0 0\n", MeshFormat::Obj, &limits);
    assert!(matches!(e, IoError::TooLarge { .. }), "{e:?}");
    let text = e.to_string();
    assert!(
        text.contains("holds more vertices than the cap of 10000")
            && text.contains("--max-input-elements"),
        "{text}"
    );
    assert!(given < 1 << 20, "read {given} bytes");
    let (e, _) = endless(b"f 1 2 3\n", MeshFormat::Obj, &limits);
    assert!(
        e.to_string()
            .contains("more triangles than the cap of 10000"),
        "{e}"
    );
    // An ASCII STL that never ends.
    let mut facet = b"solid s\n".to_vec();
    facet.extend_from_slice(
        b"facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n",
    );
    let mut source = Cycle::new(&facet[8..]);
    let e = read_surface_from_reader(
        (&b"solid s\n"[..]).chain(&mut source),
        MeshFormat::Stl,
        &limits,
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("more triangles than the cap of 10000"),
        "{e}"
    );
    // An ASCII PLY declaring more faces than the cap, followed by endless faces: refused
    // from its header.
    let header = b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
property float z\nelement face 10000000\nproperty list uchar int vertex_indices\nend_header\n\
0 0 0\n1 0 0\n0 1 0\n";
    let mut source = Cycle::new(b"3 0 1 2\n");
    let e = read_surface_from_reader((&header[..]).chain(&mut source), MeshFormat::Ply, &limits)
        .unwrap_err();
    assert!(e.to_string().contains("declares 10000000 faces"), "{e}");
    assert!(source.given < 1 << 20);
}

#[test]
fn endless_blank_lines_stop_at_the_byte_cap() {
    let limits = ReadLimits::DEFAULT.with_max_bytes(1 << 20);
    let (e, given) = endless(b"\n", MeshFormat::Obj, &limits);
    assert!(matches!(e, IoError::TooLarge { .. }), "{e:?}");
    assert!(
        e.to_string().contains("cap of 1 MB") && e.to_string().contains("--max-input-mb"),
        "{e}"
    );
    assert!(given < 2 << 20, "read {given} bytes");
}

#[test]
fn declared_counts_above_the_cap_are_refused_from_the_header() {
    // A binary STL declaring four billion triangles, followed by an endless stream.
    let mut head = vec![b' '; 80];
    head.extend_from_slice(&4_000_000_000u32.to_le_bytes());
    let mut source = Cycle::new(&[0]);
    let e = read_surface_from_reader(
        (&head[..]).chain(&mut source),
        MeshFormat::Stl,
        &ReadLimits::DEFAULT,
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("declares 4000000000 triangles"),
        "{e}"
    );
    assert!(source.given < 1 << 20);
    // Raising the cap lets a file through that the default refuses.
    let ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\
0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    let tight = ReadLimits::DEFAULT.with_max_elements(2);
    assert!(read_surface_from_reader(ply.as_bytes(), MeshFormat::Ply, &tight).is_err());
    let f =
        read_surface_from_reader(ply.as_bytes(), MeshFormat::Ply, &ReadLimits::DEFAULT).unwrap();
    assert_eq!((f.mesh.triangles().len(), f.unused_vertices), (1, 0));
}
