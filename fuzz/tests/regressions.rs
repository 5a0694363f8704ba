//! Inputs the fuzz targets found, each kept as a named test, and the checks the targets share.

use springgrid::{GridResult, generate_with};
use springgrid_fuzz::meshes::{MeshSpec, OptionSpec};
use springgrid_io::{
    MeshFormat, read_grid_from_str, read_points_obj_from_str, read_polylines_obj_from_str,
    read_surface_from_bytes,
};

/// Every reader on `bytes`: no panic, a non-empty message on error, finite positions and
/// in-range triangles on success.
pub fn read_everything(bytes: &[u8]) -> Result<(), String> {
    for format in [MeshFormat::Obj, MeshFormat::Ply, MeshFormat::Stl] {
        match read_surface_from_bytes(bytes, format) {
            Ok(mesh) => {
                let n = mesh.positions().len();
                if mesh.positions().iter().any(|p| !p.is_finite()) {
                    return Err(format!("{format:?}: a non-finite position accepted"));
                }
                if mesh.triangles().is_empty()
                    || mesh.triangles().iter().flatten().any(|&v| v as usize >= n)
                {
                    return Err(format!("{format:?}: bad triangles accepted"));
                }
            }
            Err(e) if e.to_string().trim().is_empty() => {
                return Err(format!("{format:?}: an error with no message"));
            }
            Err(_) => {}
        }
    }
    let text = String::from_utf8_lossy(bytes);
    if let Ok(grid) = read_grid_from_str(&text) {
        let n = grid.nodes.len();
        if grid
            .cells
            .iter()
            .flat_map(|c| c.nodes())
            .any(|&v| v as usize >= n)
        {
            return Err("read_grid: a cell names a missing node".into());
        }
    }
    let _ = read_polylines_obj_from_str(&text);
    let _ = read_points_obj_from_str(&text);
    Ok(())
}

/// `generate_with` on `spec` with `options`: no panic; `Ok` with finite nodes and finite
/// statistics; `Err` with a message. `Ok(None)` when the spec is not a valid mesh.
pub fn generate_checked(
    spec: &MeshSpec,
    options: &OptionSpec,
) -> Result<Option<GridResult>, String> {
    let Ok(mesh) = spec.mesh() else {
        return Ok(None);
    };
    let o = options.grid_options(spec, mesh.positions().len());
    let inputs = options.inputs(spec);
    let run = std::panic::catch_unwind(|| generate_with(&mesh, &inputs, &o, &mut |_, _, _| true));
    let Ok(run) = run else {
        let payload = run.unwrap_err();
        let text = payload
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| payload.downcast_ref::<&str>().map(|s| (*s).to_owned()))
            .unwrap_or_default();
        return Err(format!("generate_with panicked: {text}"));
    };
    match run {
        Ok(r) => {
            if r.grid.nodes.is_empty() || r.grid.cells.is_empty() {
                return Err("Ok with an empty grid".into());
            }
            let bad = r.grid.nodes.iter().filter(|p| !p.is_finite()).count();
            if bad > 0 {
                return Err(format!(
                    "Ok with {bad} of {} nodes not finite",
                    r.grid.nodes.len()
                ));
            }
            let q = &r.quality;
            for x in [q.q_mean, q.q_min, q.delta_mean, q.edge_length_mean]
                .into_iter()
                .flatten()
            {
                if !x.is_finite() {
                    return Err(format!("Ok with a non-finite statistic {x}"));
                }
            }
            Ok(Some(r))
        }
        Err(e) if e.to_string().trim().is_empty() => Err("an error with no message".into()),
        Err(_) => Ok(None),
    }
}

mod abi {
    use springgrid_fuzz::abi::{FilterCase, SG_OK};

    /// The minimal `FilterCase` with everything valid and no loops.
    fn plain_filter(size: (usize, usize), quads: bool, scale: f64) -> FilterCase {
        FilterCase {
            size,
            quads,
            scale,
            loops: Vec::new(),
            kinds: None,
            period: 0.0,
            options: None,
            bad_uv: None,
            node_count_delta: 0,
            size_delta: None,
            fewer_points: 0,
            nulls: [false; 5],
        }
    }

    /// `sg_filter` on a 2 x 3 triangle lattice at 1e214, no loops: SG_PANIC ("min > max, or
    /// either was NaN") from a cell area that overflowed. Fixed in springgrid-filter.
    #[test]
    fn test_sg_filter_fuzz_1() {
        let case = plain_filter((2, 3), false, 1.007_570_366_125_207_1e214);
        assert_eq!(case.run(), Ok(SG_OK));
    }

    /// `sg_filter` with the period 5e-324 (subnormal): SG_PANIC from the NaN areas of the
    /// unwrapping. Fixed in springgrid-filter: SG_INVALID_ARGUMENT, "the period ... is too
    /// small for u values up to 1".
    #[test]
    fn test_sg_filter_fuzz_2() {
        let mut case = plain_filter((2, 2), false, 1.0);
        case.period = 5e-324;
        assert_eq!(case.run(), Ok(2));
        assert!(
            springgrid_fuzz::abi::last_error().contains("too small for u values up to 1"),
            "{}",
            springgrid_fuzz::abi::last_error()
        );
    }
}

mod pipeline {
    use springgrid_fuzz::meshes::{MeshSpec, OptionSpec, Shape, SizeSpec};

    use super::generate_checked;

    fn options(
        size: SizeSpec,
        pattern: usize,
        size_control: bool,
        strict: [bool; 3],
    ) -> OptionSpec {
        OptionSpec {
            size,
            pattern,
            topology: 0,
            phase: 0,
            line_pair: 1,
            straight: false,
            rho: 0.1,
            size_control,
            corners: None,
            iterations: (5, 5),
            tolerance: 1e-4,
            coefficients: (1.0, 0.8),
            ring_grid_edge: 0.05,
            trims: Vec::new(),
            anchors: Vec::new(),
            strict,
        }
    }

    /// The patch at 1.6e94: LSCM called it "numerically singular" (products of four
    /// coordinates overflowed). Fixed in springgrid-lscm; the pipeline now gets past the
    /// parameterization (and any error it gives is another stage's, with a message).
    #[test]
    fn test_generate_fuzz_1_lscm_at_1e94() {
        let spec = MeshSpec {
            shape: Shape::Example(0),
            nu: 7,
            nv: 4,
            scale: 1.622_617_610_307_935e94,
            stretch: [1.0; 3],
            rotate: [0.0, 0.0],
            offset: 0.0,
        };
        let o = options(SizeSpec::Counts(4, 4), 3, false, [true; 3]);
        assert!(generate_checked(&spec, &o).is_ok());
        let mesh = spec.mesh().unwrap();
        let p = springgrid::lscm::lscm(&mesh, &springgrid::LscmOptions::DEFAULT).unwrap();
        assert!(p.uv.iter().all(|q| q.is_finite()));
    }

    /// A flat square stretched a million times and scaled by 1e150, off the origin: the
    /// initial grid panicked in Polyline::locate_length ("min > max, or either was NaN").
    /// Fixed in springgrid-geometry.
    #[test]
    fn test_generate_fuzz_2_polyline_at_1e156() {
        let spec = MeshSpec {
            shape: Shape::Warped {
                a: 0.0,
                f: 0.0,
                g: 0.0,
                b: 0.0,
                jitter: 0.0,
            },
            nu: 2,
            nv: 2,
            scale: 1e150,
            stretch: [1e6, 1.0, 1.0],
            rotate: [1.287_890_359_440_863_3, 4.746_289_028_610_05],
            offset: 1000.0,
        };
        for o in [
            options(SizeSpec::Counts(4, 3), 1, true, [false, false, true]),
            options(SizeSpec::Counts(4, 3), 3, false, [true; 3]),
        ] {
            assert!(generate_checked(&spec, &o).is_ok(), "{o:?}");
        }
    }

    /// A flat square at 1.8e155 gridded 1 x 2 with M1 and no relaxation: Ok with an infinite
    /// mean edge length (squared lengths overflowed in the quality report). Fixed in
    /// springgrid-quality.
    #[test]
    fn test_generate_fuzz_3_quality_at_1e155() {
        let spec = MeshSpec {
            shape: Shape::Warped {
                a: 0.0,
                f: 0.0,
                g: 0.0,
                b: 0.0,
                jitter: 0.0,
            },
            nu: 2,
            nv: 2,
            scale: 1.794_228_553_043_436e155,
            stretch: [1.0; 3],
            rotate: [0.0, 0.0],
            offset: 0.0,
        };
        let mut o = options(SizeSpec::Counts(1, 2), 0, false, [true; 3]);
        o.iterations = (0, 0);
        let r = generate_checked(&spec, &o).unwrap().expect("a grid");
        let l = r.quality.edge_length_mean.unwrap();
        assert!(l.is_finite() && l > 1e154, "{l}");
    }
}
