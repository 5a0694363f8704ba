use std::ptr::{null, null_mut};

use springgrid::{Cell, Example, GridOptions, GridSize, Pattern, generate};

use crate::boundary::{
    self, Error, SG_CANCELLED, SG_INVALID_ARGUMENT, SG_OK, SG_PANIC, ffi_boundary,
};
use crate::*;

fn last_error() -> String {
    let mut needed = 0;
    assert_eq!(sg_last_error_message(null_mut(), 0, &mut needed), SG_OK);
    let mut buf = vec![0 as std::ffi::c_char; needed];
    assert_eq!(
        sg_last_error_message(buf.as_mut_ptr(), needed, &mut needed),
        SG_OK
    );
    let bytes: Vec<u8> = buf
        .iter()
        .take_while(|&&c| c != 0)
        .map(|&c| c as u8)
        .collect();
    String::from_utf8(bytes).unwrap()
}

#[test]
fn version_constants_match_cargo() {
    let v = |s: &str| s.parse::<u32>().unwrap();
    assert_eq!(SPRINGGRID_VERSION_MAJOR, v(env!("CARGO_PKG_VERSION_MAJOR")));
    assert_eq!(SPRINGGRID_VERSION_MINOR, v(env!("CARGO_PKG_VERSION_MINOR")));
    assert_eq!(SPRINGGRID_VERSION_PATCH, v(env!("CARGO_PKG_VERSION_PATCH")));
    // SAFETY: sg_version returns a static NUL-terminated string.
    let s = unsafe { std::ffi::CStr::from_ptr(sg_version()) };
    assert_eq!(s.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
    assert_eq!(sg_abi_version(), SG_ABI_VERSION);
    // The header's string macro comes from ffi/cbindgen.toml.
    let toml = include_str!("../../cbindgen.toml");
    let want = format!(
        "#define SPRINGGRID_VERSION \"{}\"",
        env!("CARGO_PKG_VERSION")
    );
    assert!(toml.contains(&want), "ffi/cbindgen.toml lacks {want}");
}

#[test]
fn defaults_mirror_the_rust_defaults() {
    assert_eq!(
        sg_generate_options_default().to_rust().unwrap(),
        GridOptions::DEFAULT
    );
    let r = sg_relax_options_default().to_rust("options").unwrap();
    assert_eq!(r, springgrid::RelaxOptions::DEFAULT);
    let (i, c) = sg_initial_grid_options_default().to_rust().unwrap();
    assert_eq!(i, springgrid::InitialGridOptions::DEFAULT);
    assert_eq!(c, springgrid::CornerSpec::Auto);
    assert_eq!(
        sg_connect_options_default().to_rust().unwrap(),
        springgrid::ConnectOptions::DEFAULT
    );
    let l: springgrid::LscmOptions = sg_lscm_options_default().into();
    assert_eq!(l, springgrid::LscmOptions::DEFAULT);
}

#[test]
fn a_panic_becomes_a_status_and_the_last_error() {
    let status = ffi_boundary!({
        if true {
            panic!("boom {}", 42);
        }
        Ok(())
    });
    assert_eq!(status, SG_PANIC);
    let e = last_error();
    assert!(
        e.contains("boom 42") && e.contains("bug in springgrid"),
        "{e}"
    );
    let v: usize = ffi_boundary!(value 7, {
        let v: Vec<usize> = Vec::new();
        v[3]
    });
    assert_eq!(v, 7);
    assert!(last_error().contains("index out of bounds"));
    // The library stays usable, and a later error replaces the message.
    let status = ffi_boundary!({ Err(Error::invalid("later")) });
    assert_eq!(status, SG_INVALID_ARGUMENT);
    assert_eq!(last_error(), "later");
    // Reading the message with a short buffer leaves it alone.
    let mut needed = 0;
    let mut tiny = [0 as std::ffi::c_char; 2];
    assert_eq!(
        sg_last_error_message(tiny.as_mut_ptr(), 2, &mut needed),
        boundary::SG_BUFFER_TOO_SMALL
    );
    assert_eq!((needed, tiny), (6, [0, 0]));
    assert_eq!(last_error(), "later");
}

#[test]
fn a_caught_panic_frees_its_payload_even_one_whose_drop_panics() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static DROPPED: AtomicUsize = AtomicUsize::new(0);
    struct Counted;
    impl Drop for Counted {
        fn drop(&mut self) {
            DROPPED.fetch_add(1, Ordering::SeqCst);
        }
    }
    struct Nasty;
    impl Drop for Nasty {
        fn drop(&mut self) {
            panic!("a payload that panics when dropped");
        }
    }
    let before = DROPPED.load(Ordering::SeqCst);
    let status = ffi_boundary!({
        if true {
            std::panic::panic_any(Counted);
        }
        Ok(())
    });
    assert_eq!(status, SG_PANIC);
    // Freed, not forgotten (it leaked 24 bytes per SG_PANIC under valgrind before).
    assert_eq!(DROPPED.load(Ordering::SeqCst), before + 1);
    let v: u32 = ffi_boundary!(value 9, {
        if true {
            std::panic::panic_any(Nasty);
        }
        1
    });
    assert_eq!(v, 9);
    assert!(last_error().contains("bug in springgrid"));
    // The second panic's message does not stick to the next panic.
    let status = ffi_boundary!({
        if true {
            panic!("third");
        }
        Ok(())
    });
    assert_eq!(status, SG_PANIC);
    assert!(last_error().contains("third"), "{}", last_error());
}

#[test]
fn warning_numbers_and_names_are_the_cores() {
    use springgrid::WarningKind as K;
    let kinds = [
        (K::FoldedCells, SG_WARNING_FOLDED_CELLS),
        (K::PoorCells, SG_WARNING_POOR_CELLS),
        (K::OffSurface, SG_WARNING_OFF_SURFACE),
        (K::EdgeLength, SG_WARNING_EDGE_LENGTH),
        (K::StepLimit, SG_WARNING_STEP_LIMIT),
        (K::Planarity, SG_WARNING_PLANARITY),
    ];
    for (kind, code) in kinds {
        assert_eq!(kind.code(), code);
        // SAFETY: a static NUL-terminated string.
        let name = unsafe { std::ffi::CStr::from_ptr(sg_warning_name(code)) };
        assert_eq!(name.to_str().unwrap(), kind.name());
    }
    // SAFETY: as above.
    let unknown = unsafe { std::ffi::CStr::from_ptr(sg_warning_name(0)) };
    assert_eq!(unknown.to_str().unwrap(), "unknown");
    assert_eq!(
        sg_generate_options_default().max_nodes,
        GridOptions::DEFAULT_MAX_NODES
    );
    assert_eq!(SG_DEFAULT_MAX_NODES, GridOptions::DEFAULT_MAX_NODES);
}

#[test]
fn sg_max_count_is_the_pipelines_limit() {
    let mesh = Example::Patch.mesh(6, 4);
    let with = |n| GridOptions {
        size: GridSize::Counts { n, m: 1 },
        ..GridOptions::DEFAULT
    };
    let refused = generate(&mesh, &with(SG_MAX_COUNT + 1), &mut |_, _, _| true).unwrap_err();
    assert!(refused.to_string().contains("5000"), "{refused}");
    // SG_MAX_COUNT itself passes the count check (cancelled at the first stage: no work).
    let at_limit = generate(&mesh, &with(SG_MAX_COUNT), &mut |_, _, _| false).unwrap_err();
    assert_eq!(at_limit, springgrid::GridError::Cancelled);
}

#[test]
fn the_last_error_is_per_thread() {
    let status = ffi_boundary!({ Err(Error::invalid("main thread")) });
    assert_eq!(status, SG_INVALID_ARGUMENT);
    std::thread::spawn(|| assert_eq!(last_error(), ""))
        .join()
        .unwrap();
    assert_eq!(last_error(), "main thread");
}

/// Runs `sg_generate` on the patch at `nu x nv` and returns nodes, cells and q.
fn generate_through_abi(options: &sg_generate_options) -> (Vec<f64>, Vec<u32>, Vec<f64>) {
    let mut s = null_mut();
    assert_eq!(sg_example_surface(SG_EXAMPLE_PATCH, 30, 20, &mut s), SG_OK);
    let mut r = null_mut();
    assert_eq!(sg_generate(s, options, None, null_mut(), &mut r), SG_OK);
    let mut n = 0;
    assert_eq!(sg_grid_result_nodes(r, null_mut(), 0, &mut n), SG_OK);
    let mut nodes = vec![0.0; n];
    assert_eq!(
        sg_grid_result_nodes(r, nodes.as_mut_ptr(), n, &mut n),
        SG_OK
    );
    assert_eq!(sg_grid_result_cells(r, null_mut(), 0, &mut n), SG_OK);
    let mut cells = vec![0; n];
    assert_eq!(
        sg_grid_result_cells(r, cells.as_mut_ptr(), n, &mut n),
        SG_OK
    );
    assert_eq!(sg_grid_result_cell_q(r, null_mut(), 0, &mut n), SG_OK);
    let mut q = vec![0.0; n];
    assert_eq!(sg_grid_result_cell_q(r, q.as_mut_ptr(), n, &mut n), SG_OK);
    sg_grid_result_free(r);
    sg_surface_free(s);
    (nodes, cells, q)
}

#[test]
fn generate_through_the_abi_equals_the_rust_api_bit_for_bit() {
    let mut o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 3.0;
    o.pattern = SG_PATTERN_M1;
    let (nodes, cells, q) = generate_through_abi(&o);
    let mesh = Example::Patch.mesh(30, 20);
    let rust = generate(
        &mesh,
        &GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(3.0))
            .with_pattern(Pattern::M1),
        &mut |_, _, _| true,
    )
    .unwrap();
    let want: Vec<u64> = rust
        .grid
        .nodes
        .iter()
        .flat_map(|p| p.to_array())
        .map(f64::to_bits)
        .collect();
    assert_eq!(nodes.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), want);
    let want_cells: Vec<u32> = rust
        .grid
        .cells
        .iter()
        .flat_map(|c| match *c {
            Cell::Tri([a, b, c]) => [a, b, c, SG_NO_NODE],
            Cell::Quad(q) => q,
        })
        .collect();
    assert_eq!(cells, want_cells);
    let q_bits: Vec<u64> = q.iter().map(|x| x.to_bits()).collect();
    assert_eq!(
        q_bits,
        rust.quality
            .cell_q
            .iter()
            .map(|x| x.to_bits())
            .collect::<Vec<_>>()
    );
}

#[test]
fn stages_through_the_abi_equal_the_pipeline() {
    // LSCM -> initial grid -> connect through the C ABI against the Rust stages.
    let mut s = null_mut();
    assert_eq!(sg_example_surface(SG_EXAMPLE_PATCH, 30, 20, &mut s), SG_OK);
    let mut p = null_mut();
    assert_eq!(sg_lscm(s, null(), &mut p), SG_OK);
    let mut n = 0;
    assert_eq!(sg_parameterization_uv(p, null_mut(), 0, &mut n), SG_OK);
    let mut uv = vec![0.0; n];
    assert_eq!(sg_parameterization_uv(p, uv.as_mut_ptr(), n, &mut n), SG_OK);
    let mesh = Example::Patch.mesh(30, 20);
    let rust_uv = springgrid::lscm::lscm(&mesh, &springgrid::LscmOptions::DEFAULT)
        .unwrap()
        .uv;
    assert_eq!(
        uv.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        rust_uv
            .iter()
            .flat_map(|q| q.to_array())
            .map(f64::to_bits)
            .collect::<Vec<_>>()
    );
    let mut io = sg_initial_grid_options_default();
    io.n = 8;
    io.m = 5;
    let mut ig = null_mut();
    assert_eq!(
        sg_initial_grid_new(s, uv.as_ptr(), uv.len() / 2, &io, &mut ig),
        SG_OK
    );
    let (rows, cols) = (sg_initial_grid_rows(ig), sg_initial_grid_cols(ig));
    assert_eq!((rows, cols), (7, 10));
    assert_eq!(sg_initial_grid_positions(ig, null_mut(), 0, &mut n), SG_OK);
    let mut pos = vec![0.0; n];
    assert_eq!(
        sg_initial_grid_positions(ig, pos.as_mut_ptr(), n, &mut n),
        SG_OK
    );
    let sides = springgrid::geometry::PatchSides::new(&mesh, springgrid::CornerSpec::Auto).unwrap();
    let rust_ig = springgrid::initial::initial_grid(
        &mesh,
        &rust_uv,
        &sides,
        &springgrid::InitialGridOptions::DEFAULT.with_counts(8, 5),
    )
    .unwrap();
    assert_eq!(
        pos.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        rust_ig
            .nodes
            .positions
            .iter()
            .flat_map(|q| q.to_array())
            .map(f64::to_bits)
            .collect::<Vec<_>>()
    );
    let mut g = null_mut();
    assert_eq!(
        sg_connect(pos.as_ptr(), rows, cols, false, null(), &mut g),
        SG_OK
    );
    let c = springgrid::connection::connect(&rust_ig.nodes, &springgrid::ConnectOptions::DEFAULT)
        .unwrap();
    // SAFETY: `g` is a live grid handle just returned.
    let gr = unsafe { &*g };
    assert_eq!(gr.grid, c.grid);
    assert_eq!(gr.lines, c.lines);
    // Cancel from the callback at a later step of sg_relax: SG_CANCELLED, no output.
    unsafe extern "C" fn stop_at_3(_: *mut std::ffi::c_void, _: u32, it: usize, _: f64) -> bool {
        it < 3
    }
    let mut out = null_mut();
    assert_eq!(
        sg_relax(
            s,
            g,
            null(),
            null(),
            Some(stop_at_3),
            null_mut(),
            &mut out,
            null_mut()
        ),
        SG_CANCELLED
    );
    assert!(out.is_null());
    sg_grid_free(g);
    sg_initial_grid_free(ig);
    sg_parameterization_free(p);
    sg_surface_free(s);
}

#[test]
fn uniform_crosses_the_abi_both_ways_and_reports_its_cone() {
    let d = sg_generate_options_default();
    assert!(!d.uniform);
    let on = sg_generate_options { uniform: true, ..d };
    let rust = on.to_rust().unwrap();
    assert_eq!(rust, GridOptions::DEFAULT.with_uniform(true));
    assert_eq!(sg_generate_options::from_rust(&rust), on);

    // On the patch: the Rust API's grid bit for bit, and its flat lattice in the report.
    let o = sg_generate_options {
        size: SG_SIZE_EDGE_LENGTH,
        edge_length: 3.0,
        ..on
    };
    let mesh = Example::Patch.mesh(30, 20);
    let want = generate(
        &mesh,
        &GridOptions::DEFAULT
            .with_size(GridSize::EdgeLength(3.0))
            .with_uniform(true),
        &mut |_, _, _| true,
    )
    .unwrap();
    let cone = want.resolved.uniform.unwrap();
    assert_eq!((cone.turn, cone.beta), (0, 1.0));
    let (nodes, _, q) = generate_through_abi(&o);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let want_nodes: Vec<f64> = want.grid.nodes.iter().flat_map(|p| p.to_array()).collect();
    assert_eq!(bits(&nodes), bits(&want_nodes));
    assert_eq!(bits(&q), bits(&want.quality.cell_q));

    let report = |o: &sg_generate_options| {
        let mut s = null_mut();
        assert_eq!(sg_example_surface(SG_EXAMPLE_PATCH, 30, 20, &mut s), SG_OK);
        let mut r = null_mut();
        assert_eq!(sg_generate(s, o, None, null_mut(), &mut r), SG_OK);
        let mut rep = sg_generate_report::default();
        assert_eq!(sg_grid_result_get_report(r, &mut rep), SG_OK);
        sg_grid_result_free(r);
        sg_surface_free(s);
        rep
    };
    let rep = report(&o);
    assert_eq!((rep.uniform_turn, rep.uniform_beta), (0, 1.0));
    // Off: beta 0, so a caller can tell.
    let rep = report(&sg_generate_options {
        uniform: false,
        ..o
    });
    assert_eq!((rep.uniform_turn, rep.uniform_beta), (0, 0.0));
}

#[test]
fn uniform_with_planar_is_refused_naming_it() {
    let mut s = null_mut();
    assert_eq!(sg_example_surface(SG_EXAMPLE_PATCH, 12, 8, &mut s), SG_OK);
    let o = sg_generate_options {
        uniform: true,
        pattern: SG_PATTERN_M1,
        planar: 0.001,
        ..sg_generate_options_default()
    };
    let untouched = std::ptr::dangling_mut::<sg_grid_result>();
    let mut r = untouched;
    assert_eq!(
        sg_generate(s, &o, None, null_mut(), &mut r),
        SG_INVALID_ARGUMENT
    );
    assert_eq!(r, untouched);
    let e = last_error();
    assert!(e.contains("planar") && e.contains("uniform lengths"), "{e}");
    // A byte that is neither true nor false where `uniform` is: refused, not read.
    let mut raw = std::mem::MaybeUninit::new(sg_generate_options_default());
    // SAFETY: the offset is within the struct; the byte is only read as a byte (ptr.rs).
    unsafe {
        raw.as_mut_ptr()
            .cast::<u8>()
            .add(std::mem::offset_of!(sg_generate_options, uniform))
            .write(7);
    }
    assert_eq!(
        sg_generate(s, raw.as_ptr(), None, null_mut(), &mut r),
        SG_INVALID_ARGUMENT
    );
    assert!(last_error().contains("uniform holds 7"), "{}", last_error());
    sg_surface_free(s);
}
