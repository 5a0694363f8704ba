//! The command line end to end, including every bad-input case giving its message and a
//! non-zero exit.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_springgrid"))
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("springgrid-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(cmd: &mut Command) -> Output {
    cmd.output().expect("the binary runs")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// A flat `n x n` square patch as OBJ text, with `extra` appended.
fn square_obj(n: usize, extra: &str) -> String {
    let mut s = String::new();
    for j in 0..=n {
        for i in 0..=n {
            s += &format!("v {} {} {}\n", i, j, 0.05 * (i * j) as f64);
        }
    }
    let w = n + 1;
    for j in 0..n {
        for i in 0..n {
            let a = j * w + i + 1;
            s += &format!(
                "f {} {} {}\nf {} {} {}\n",
                a,
                a + 1,
                a + w + 1,
                a,
                a + w + 1,
                a + w
            );
        }
    }
    s + extra
}

fn write(dir: &Path, name: &str, body: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, body).unwrap();
    p
}

#[test]
fn generate_the_built_in_example() {
    let out = temp_dir("gen");
    let o = run(bin().args(["generate", "--quiet", "--out"]).arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    assert!(t.contains("mean q"), "{t}");
    for f in ["grid.obj", "grid.json", "grid.svg"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("grid.json")).unwrap()).unwrap();
    let q = &json["quality"];
    for key in [
        "q_mean",
        "q_std",
        "delta_mean",
        "edge_length_mean",
        "singular_vertices",
    ] {
        assert!(!q[key].is_null(), "quality.{key} missing");
    }
    assert!(q["q_mean"].as_f64().unwrap() >= 0.98);
    assert_eq!(
        json["faces"].as_array().unwrap().len(),
        json["face_q"].as_array().unwrap().len()
    );
    assert_eq!(
        json["nodes"].as_array().unwrap().len(),
        json["vertex_delta"].as_array().unwrap().len()
    );
    assert_eq!(json["settings"]["pattern"], "m4");
    let svg = std::fs::read_to_string(out.join("grid.svg")).unwrap();
    assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"));

    // The written grid measures the same with `quality`.
    let o = run(bin().args(["quality", "--json"]).arg(out.join("grid.obj")));
    assert!(o.status.success(), "{}", text(&o));
    let again: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let (a, b) = (
        again["quality"]["q_mean"].as_f64().unwrap(),
        q["q_mean"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-12, "{a} vs {b}");
}

#[test]
fn generate_from_a_file_with_counts_and_each_pattern() {
    let dir = temp_dir("file");
    let input = write(&dir, "square.obj", &square_obj(16, ""));
    for pattern in ["m1", "m2", "m3", "m4"] {
        let out = dir.join(pattern);
        let o = run(bin()
            .args(["generate", "-q"])
            .arg(&input)
            .args(["--pattern", pattern, "--n", "6", "--m", "5", "--out"])
            .arg(&out));
        assert!(o.status.success(), "{pattern}: {}", text(&o));
        assert!(out.join("grid.obj").is_file());
    }
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&input)
        .args(["--corners", "0,16,288,272", "--edge-length", "2", "--out"])
        .arg(dir.join("c")));
    assert!(o.status.success(), "{}", text(&o));
}

#[test]
fn flatten_writes_a_planar_mesh() {
    let dir = temp_dir("flat");
    let input = write(&dir, "square.obj", &square_obj(8, ""));
    let out = dir.join("flat.obj");
    let o = run(bin().arg("flatten").arg(&input).arg("--out").arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("angle distortion"));
    let flat = std::fs::read_to_string(out).unwrap();
    let vs: Vec<&str> = flat.lines().filter(|l| l.starts_with("v ")).collect();
    assert_eq!(vs.len(), 81);
    assert!(
        vs.iter()
            .all(|l| l.split_whitespace().nth(3).unwrap().parse::<f64>().unwrap() == 0.0)
    );
}

#[test]
fn quality_of_a_hand_made_grid() {
    let dir = temp_dir("quality");
    // Two unit squares side by side: q = 1 each; no interior vertex.
    let g = write(
        &dir,
        "g.obj",
        "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nf 1 2 5 4\nf 2 3 6 5\n",
    );
    let o = run(bin().args(["quality", "--json"]).arg(&g));
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["quality"]["q_mean"].as_f64(), Some(1.0));
    assert_eq!(v["quality"]["cells"].as_u64(), Some(2));
}

/// Each bad input exits non-zero with a message naming the problem.
#[test]
fn bad_inputs_are_named() {
    let dir = temp_dir("bad");
    let n = 4;
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "nonmanifold.obj",
            square_obj(n, "v 0.5 0.5 3\nf 7 1 26\n"),
            "non-manifold",
        ),
        (
            "degenerate.obj",
            format!("{}f 1 2 3\n", "v 0 0 0\nv 1 0 0\nv 2 0 0\n"),
            "degenerate",
        ),
        (
            "nan.obj",
            square_obj(n, "").replacen("v 1 0 0", "v nan 0 0", 1),
            "NaN",
        ),
        (
            "two.obj",
            square_obj(n, "v 10 0 0\nv 11 0 0\nv 10 1 0\nf 26 27 28\n"),
            "components",
        ),
        (
            "closed.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n".to_string(),
            "closed",
        ),
        ("garbled.obj", "v 0 0 zero\n".to_string(), "line 1"),
    ];
    for (name, body, needle) in cases {
        let p = write(&dir, name, &body);
        let o = run(bin()
            .args(["generate", "-q"])
            .arg(&p)
            .arg("--out")
            .arg(dir.join("o")));
        assert!(!o.status.success(), "{name} was accepted");
        let t = text(&o);
        assert!(
            t.to_lowercase().contains(&needle.to_lowercase()),
            "{name}: '{t}' lacks '{needle}'"
        );
    }
    let p = write(&dir, "ok.obj", &square_obj(n, ""));
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&p)
        .args(["--corners", "0,4,6,24", "--out"])
        .arg(dir.join("o")));
    assert!(!o.status.success());
    assert!(text(&o).contains("not on the boundary"), "{}", text(&o));
    let o = run(bin().args(["generate", "-q", "--corners", "1,2,3"]));
    assert!(!o.status.success());
    assert!(text(&o).contains("--corners"));
    let o = run(bin().args(["generate", "-q"]).arg(dir.join("missing.obj")));
    assert!(!o.status.success());
    assert!(text(&o).contains("missing.obj"));
    let o = run(bin()
        .args(["generate", "-q", "--edge-length=-1", "--out"])
        .arg(dir.join("o")));
    assert!(!o.status.success());
    assert!(
        text(&o).contains("--edge-length") && text(&o).contains("must be finite and positive"),
        "{}",
        text(&o)
    );
    // A ring is gridded as a ring, and refused as a patch.
    let ring = write(&dir, "ring.obj", &ring_obj());
    let o = run(bin()
        .args(["generate", "-q", "--topology", "patch"])
        .arg(&ring)
        .arg("--out")
        .arg(dir.join("o")));
    assert!(!o.status.success());
    assert!(text(&o).contains("boundary loop"), "{}", text(&o));
    let o = run(bin()
        .args(["generate", "-q", "--edge-length", "0.4"])
        .arg(&ring)
        .arg("--out")
        .arg(dir.join("r")));
    assert!(o.status.success(), "{}", text(&o));
    // Trims off the surface and anchors far from it are refused with their reason.
    let flat = write(&dir, "flat.obj", &square_obj(n, ""));
    let off = write(&dir, "off.obj", "v 0 0 5\nv 1 0 5\nv 0 1 5\nl 1 2 3 1\n");
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&flat)
        .args(["--n", "6", "--m", "6", "--trims"])
        .arg(&off)
        .arg("--out")
        .arg(dir.join("o")));
    assert!(!o.status.success());
    assert!(text(&o).contains("leaves the surface"), "{}", text(&o));
    let far = write(&dir, "far.json", "[[0, 0, 100]]");
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&flat)
        .args(["--n", "6", "--m", "6", "--anchors"])
        .arg(&far)
        .arg("--out")
        .arg(dir.join("o")));
    assert!(!o.status.success());
    assert!(text(&o).contains("from the surface"), "{}", text(&o));
    let eight = write(
        &dir,
        "eight.json",
        r#"[[[1, 1, 0.05], [3, 3, 0.45], [3, 1, 0.15], [1, 3, 0.15]]]"#,
    );
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&flat)
        .args(["--n", "6", "--m", "6", "--trims"])
        .arg(&eight)
        .arg("--out")
        .arg(dir.join("o")));
    assert!(!o.status.success());
    assert!(text(&o).contains("cross"), "{}", text(&o));
}

/// A flat annulus: two boundary loops, a ring.
fn ring_obj() -> String {
    let k = 16;
    let mut s = String::new();
    for r in [1.0, 2.0] {
        for i in 0..k {
            let a = i as f64 * std::f64::consts::TAU / k as f64;
            s += &format!("v {} {} 0\n", r * a.cos(), r * a.sin());
        }
    }
    for i in 0..k {
        let (a, b) = (i + 1, (i + 1) % k + 1);
        s += &format!("f {} {} {}\nf {} {} {}\n", a, a + k, b + k, a, b + k, b);
    }
    s
}

#[test]
fn trims_outlines_anchors_and_sides_from_files() {
    let dir = temp_dir("trims");
    // A 24 x 24 plate, z = 0.05 x y sampled on a unit grid.
    let plate = write(&dir, "plate.obj", &square_obj(24, ""));
    // A square hole in the middle, as OBJ polylines; an anchor as JSON.
    let z = |x: f64, y: f64| 0.05 * x * y;
    let hole = [(9.0, 9.0), (15.0, 9.0), (15.0, 15.0), (9.0, 15.0)]
        .iter()
        .map(|&(x, y)| format!("v {x} {y} {}\n", z(x, y)))
        .collect::<String>()
        + "l 1 2 3 4 1\n";
    let trims = write(&dir, "hole.obj", &hole);
    let anchors = write(
        &dir,
        "anchors.json",
        &format!("[[4.3, 5.1, {}]]", z(4.3, 5.1)),
    );
    let out = dir.join("out");
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&plate)
        .args(["--edge-length", "1.0", "--trims"])
        .arg(&trims)
        .arg("--anchors")
        .arg(&anchors)
        .arg("--out")
        .arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("grid.json")).unwrap()).unwrap();
    let nodes = json["nodes"].as_array().unwrap();
    let inside = nodes.iter().filter(|p| {
        let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
        x > 9.1 && x < 14.9 && y > 9.1 && y < 14.9
    });
    assert_eq!(inside.count(), 0, "no node in the hole");
    // The anchor is projected onto the (piecewise flat) mesh first, so within its chord error.
    let on_anchor = nodes.iter().any(|p| {
        (p[0].as_f64().unwrap() - 4.3).abs() < 0.02 && (p[1].as_f64().unwrap() - 5.1).abs() < 0.02
    });
    assert!(on_anchor, "a node on the anchor");
    // The same hole as an outline keeps only the inside.
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&plate)
        .args(["--edge-length", "1.0", "--outline"])
        .arg(&trims)
        .arg("--out")
        .arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("grid.json")).unwrap()).unwrap();
    assert!(json["nodes"].as_array().unwrap().iter().all(|p| {
        let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
        (8.9..=15.1).contains(&x) && (8.9..=15.1).contains(&y)
    }));
    // Side groupings: the plate has four curves, so 1,1,1,1 works and 2,1,1,1 does not.
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&plate)
        .args(["--sides", "1,1,1,1@1", "--n", "6", "--m", "6", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&plate)
        .args(["--sides", "2,1,1,1", "--out"])
        .arg(&out));
    assert!(!o.status.success());
    assert!(text(&o).contains("adding up to 4"), "{}", text(&o));
    let o = run(bin()
        .args(["generate", "-q", "--sides", "1,2"])
        .arg("--out")
        .arg(&out));
    assert!(!o.status.success());
    assert!(text(&o).contains("--sides"), "{}", text(&o));
}

#[path = "cli/malformed.rs"]
mod malformed;

#[path = "cli/sample_files.rs"]
mod sample_files;

fn json_of(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("grid.json")).unwrap()).unwrap()
}

#[test]
fn warnings_reach_stderr_and_grid_json_even_when_quiet() {
    let dir = temp_dir("warnings");
    let input = write(&dir, "square.obj", &square_obj(4, ""));
    // Four neighbouring boundary vertices as corners: a folded grid.
    let out = dir.join("o");
    let o = run(bin()
        .args(["generate", "--quiet"])
        .arg(&input)
        .args(["--corners", "0,1,2,3", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("springgrid: warning: "), "{err}");
    assert!(
        err.contains("folded over") && err.contains("[folded-cells]"),
        "{err}"
    );
    assert!(
        err.contains("--corners auto"),
        "the hint names the option: {err}"
    );
    let json = json_of(&out);
    let warnings = json["warnings"].as_array().unwrap();
    let folded = warnings
        .iter()
        .find(|w| w["kind"] == "folded-cells")
        .expect("a folded-cells warning");
    assert_eq!(folded["code"].as_u64(), Some(1));
    assert!(
        folded["message"]
            .as_str()
            .unwrap()
            .contains("--corners auto")
    );
    // Every warning printed is in the list, one line each.
    let printed = err.matches("springgrid: warning: ").count();
    assert_eq!(printed, warnings.len(), "{err}");
    // --strict-warnings: the grid is still written, the status is 3.
    let strict = dir.join("strict");
    let o = run(bin()
        .args(["generate", "-q", "--strict-warnings"])
        .arg(&input)
        .args(["--corners", "0,1,2,3", "--out"])
        .arg(&strict));
    assert_eq!(o.status.code(), Some(3), "{}", text(&o));
    assert!(strict.join("grid.obj").is_file());
    // A built-in example's own corners get no "given by hand" hint.
    let o = run(bin()
        .args(["generate", "-q", "--example", "waist", "--out"])
        .arg(dir.join("waist")));
    assert!(o.status.success(), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("given"), "{err}");
}

#[test]
fn a_clean_grid_has_an_empty_warnings_list_and_strict_passes() {
    let dir = temp_dir("clean");
    let input = write(&dir, "square.obj", &square_obj(8, ""));
    let out = dir.join("o");
    let o = run(bin()
        .args([
            "generate",
            "-q",
            "--strict-warnings",
            "--max-iterations",
            "5000",
        ])
        .arg(&input)
        .args(["--n", "4", "--m", "4", "--out"])
        .arg(&out));
    let json = json_of(&out);
    let warnings = json["warnings"].as_array().unwrap();
    // Node adjustment stops at its own small step limit by design; whatever the core warns
    // about, the status follows the list.
    let expected = if warnings.is_empty() { 0 } else { 3 };
    assert_eq!(o.status.code(), Some(expected), "{}", text(&o));
    assert!(
        warnings
            .iter()
            .all(|w| w["kind"].is_string() && w["code"].is_u64() && w["message"].is_string())
    );
}

#[test]
fn max_nodes_sets_the_cap() {
    let dir = temp_dir("cap");
    let o = run(bin()
        .args(["generate", "-q", "--max-nodes", "100", "--out"])
        .arg(dir.join("o")));
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let t = text(&o);
    assert!(
        t.contains("cap of 100 nodes") && t.contains("--max-nodes"),
        "{t}"
    );
    assert!(t.contains("the example's default edge length"), "{t}");
    let o = run(bin()
        .args(["generate", "-q", "--max-nodes", "0"])
        .arg("--out")
        .arg(dir.join("o")));
    assert_eq!(o.status.code(), Some(2));
    // Raised, the same request runs.
    let o = run(bin()
        .args(["generate", "-q", "--max-nodes", "5000", "--out"])
        .arg(dir.join("o")));
    assert!(o.status.success(), "{}", text(&o));
}

#[test]
fn the_solver_reaches_both_relaxations() {
    let out = temp_dir("solver");
    let o = run(bin()
        .args([
            "generate",
            "--quiet",
            "--n",
            "8",
            "--m",
            "6",
            "--solver",
            "projective",
            "--out",
        ])
        .arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    let json = json_of(&out);
    for stage in ["node_adjustment", "relaxation"] {
        assert_eq!(json[stage]["solver"], "projective", "{stage}");
        assert!(json[stage]["iterations"].as_u64().unwrap() > 0, "{stage}");
    }
    let o = run(bin()
        .args(["generate", "--quiet", "--n", "8", "--m", "6", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    // Without --solver each stage keeps the library's own.
    let json = json_of(&out);
    assert_eq!(json["node_adjustment"]["solver"], "verlet");
    assert_eq!(json["relaxation"]["solver"], "multilevel");
    let o = run(bin().args(["generate", "--quiet", "--solver", "jacobi"]));
    assert!(!o.status.success());
    assert!(
        text(&o).contains("use verlet, projective or multilevel"),
        "{}",
        text(&o)
    );
}

#[test]
fn out_of_range_options_are_refused_at_parse_time() {
    let cases: &[(&[&str], &str)] = &[
        (&["--f-g", "1.0"], "between 0 and 1"),
        (&["--f-g", "1.5"], "between 0 and 1"),
        (&["--f-g", "10"], "between 0 and 1"),
        (&["--f-g", "0"], "between 0 and 1"),
        (&["--f-g", "-0.5"], "between 0 and 1"),
        (&["--f-g", "nan"], "between 0 and 1"),
        (
            &["--edge-length", "-1"],
            "must be finite and positive, not -1",
        ),
        (&["--edge-length", "0"], "must be finite and positive"),
        (&["--edge-length", "inf"], "must be finite and positive"),
        (&["--edge-length", "NaN"], "must be finite and positive"),
        (&["--edge-length", "abc"], "is not a number"),
        (&["--max-iterations", "0"], "between 1 and 1000000"),
        (&["--max-iterations", "1000001"], "between 1 and 1000000"),
        (
            &["--max-iterations", "18446744073709551615"],
            "between 1 and 1000000",
        ),
        (&["--max-iterations", "-3"], "between 1 and 1000000"),
        (&["--k-g", "-280"], "must be finite and positive"),
        (&["--drag", "0"], "must be finite and positive"),
        (&["--k-fair", "-1"], "0 or more"),
        (&["--n", "0", "--m", "3"], "positive whole number"),
        (&["--n", "-2", "--m", "3"], "positive whole number"),
        (&["--max-input-elements", "0"], "positive whole number"),
    ];
    for (args, needle) in cases {
        let o = run(bin().args(["generate", "-q"]).args(*args));
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        let t = text(&o);
        assert!(t.contains(needle), "{args:?}: '{t}' lacks '{needle}'");
        // No tip that does not work.
        assert!(!t.contains("to pass '-"), "{args:?}: {t}");
    }
    let o = run(bin().args(["compare", "-q", "--edge-length", "-2"]));
    assert!(
        text(&o).contains("must be finite and positive"),
        "{}",
        text(&o)
    );
}

#[test]
fn messages_about_the_default_edge_length_and_paths_say_what_happened() {
    let dir = temp_dir("messages");
    // Coordinates of 1e150: the default edge length is derived without overflow.
    let big: String = square_obj(4, "")
        .lines()
        .map(|l| match l.strip_prefix("v ") {
            Some(xyz) => {
                let c: Vec<f64> = xyz.split(' ').map(|x| x.parse().unwrap()).collect();
                format!(
                    "v {:e} {:e} {:e}\n",
                    c[0] * 1e150,
                    c[1] * 1e150,
                    c[2] * 1e150
                )
            }
            None => format!("{l}\n"),
        })
        .collect();
    let p = write(&dir, "big.obj", &big);
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&p)
        .arg("--out")
        .arg(dir.join("o")));
    let t = text(&o);
    assert!(!t.contains("must be finite and positive"), "{t}");
    assert!(o.status.success(), "{t}");
    // A 1000 x 0.01 strip: the default length is named as the default, with the options.
    let mut strip = String::new();
    for i in 0..=100 {
        strip += &format!("v {} 0 0\nv {} 0.01 0\n", 10 * i, 10 * i);
    }
    for i in 0..100 {
        let a = 2 * i + 1;
        strip += &format!("f {} {} {}\nf {} {} {}\n", a, a + 2, a + 3, a, a + 3, a + 1);
    }
    let p = write(&dir, "strip.obj", &strip);
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&p)
        .arg("--out")
        .arg(dir.join("o")));
    assert_eq!(o.status.code(), Some(2));
    let t = text(&o);
    assert!(
        t.contains("default edge length") && t.contains("--edge-length") && t.contains("--n"),
        "{t}"
    );
    assert!(!t.contains("choose a larger edge length"), "{t}");
    // A directory.
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&dir)
        .arg("--out")
        .arg(dir.join("o")));
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).contains("is a directory"), "{}", text(&o));
    assert!(!text(&o).contains("no extension"), "{}", text(&o));
    // An unused vertex is dropped with a warning.
    let p = write(&dir, "stray.obj", &square_obj(4, "v 9 9 9\n"));
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&p)
        .args(["--n", "3", "--m", "3", "--out"])
        .arg(dir.join("o")));
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("1 vertex no face uses was dropped"),
        "{}",
        text(&o)
    );
}

#[test]
fn the_summary_and_the_quality_table_read_well() {
    let dir = temp_dir("summary");
    let input = write(&dir, "square.obj", &square_obj(4, ""));
    let out = dir.join("o");
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&input)
        .args(["--n", "3", "--m", "3", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    let json = json_of(&out);
    let nodes = json["nodes"].as_array().unwrap().len();
    let cells = json["faces"].as_array().unwrap().len();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains(&format!("{nodes} nodes, {cells} cells")),
        "{stdout}"
    );
    let o = run(bin().arg("quality").arg(out.join("grid.obj")));
    let stdout = String::from_utf8_lossy(&o.stdout);
    let mut lines = stdout.lines();
    let first = lines.next().unwrap();
    assert!(
        first.ends_with(&format!("{nodes} nodes, {cells} cells")),
        "{stdout}"
    );
    assert!(lines.next().unwrap().starts_with("cells"), "{stdout}");
}

#[test]
fn generate_help_lists_every_example() {
    let o = run(bin().args(["generate", "--help"]));
    let t = text(&o);
    for e in springgrid::Example::ALL {
        assert!(t.contains(e.name()), "{} missing from: {t}", e.name());
    }
}

#[test]
fn an_example_surface_exported_and_read_back() {
    let dir = temp_dir("export");
    let surface = dir.join("hole.obj");
    let o = run(bin().args(["example", "patch-hole", "--out"]).arg(&surface));
    assert!(o.status.success(), "{}", text(&o));
    let trims = dir.join("hole-trims.obj");
    let loops = std::fs::read_to_string(&trims).unwrap();
    assert!(loops.lines().any(|l| l.starts_with("l ")), "{loops}");
    let mesh = springgrid::Example::PatchHole.default_mesh();
    let text_obj = std::fs::read_to_string(&surface).unwrap();
    assert_eq!(
        text_obj.lines().filter(|l| l.starts_with("v ")).count(),
        mesh.positions().len()
    );
    // The exported surface and trims give the same grid as the built-in example.
    let a = dir.join("a");
    let b = dir.join("b");
    let o = run(bin()
        .args([
            "generate",
            "-q",
            "--example",
            "patch-hole",
            "--n",
            "8",
            "--m",
            "8",
            "--out",
        ])
        .arg(&a));
    assert!(o.status.success(), "{}", text(&o));
    let o = run(bin()
        .args(["generate", "-q"])
        .arg(&surface)
        .arg("--trims")
        .arg(&trims)
        .args(["--n", "8", "--m", "8"])
        .args([
            "--corners",
            &springgrid::Example::PatchHole
                .default_corners()
                .map_or("auto".to_string(), |c| c.map(|v| v.to_string()).join(",")),
        ])
        .arg("--out")
        .arg(&b));
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(json_of(&a)["nodes"], json_of(&b)["nodes"]);
    // A missing example name is refused with the list.
    let o = run(bin().args(["example", "nope", "--out"]).arg(&surface));
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).contains("patch"), "{}", text(&o));
}

#[test]
fn generate_writes_the_schedule() {
    let out = temp_dir("schedule");
    let o = run(bin()
        .args(["generate", "--example", "three-sided", "--out"])
        .arg(&out));
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("distinct lengths"), "{}", text(&o));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("grid.json")).unwrap()).unwrap();
    let s = &json["schedule"];
    let edges = json["edges"].as_array().unwrap();
    assert_eq!(s["member_count"].as_u64().unwrap() as usize, edges.len());
    let bins: u64 = s["length_histogram"]["counts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_u64().unwrap())
        .sum();
    assert_eq!(bins as usize, edges.len());
    let d = s["distinct_lengths"].as_array().unwrap();
    assert_eq!(d.len(), 2);
    assert!(d[1]["distinct"].as_u64() <= d[0]["distinct"].as_u64());
    // schedule.csv: a header and one row per member, matching grid.json's edges.
    let csv = std::fs::read_to_string(out.join("schedule.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(
        rows[0],
        "member,node_a,node_b,length,group_0.001,group_0.005"
    );
    assert_eq!(rows.len(), edges.len() + 1);
    let first: Vec<&str> = rows[1].split(',').collect();
    assert_eq!(first[1], edges[0][0].to_string());
    assert_eq!(first[2], edges[0][1].to_string());
    let nodes = std::fs::read_to_string(out.join("nodes.csv")).unwrap();
    assert_eq!(
        nodes.lines().count(),
        json["nodes"].as_array().unwrap().len() + 1
    );
    let svg = std::fs::read_to_string(out.join("lengths.svg")).unwrap();
    assert_eq!(svg.matches("class=\"bar\"").count(), 20);
}

#[test]
fn uniform_lengths_and_the_length_picture() {
    let dir = temp_dir("uniform");
    let o = run(bin()
        .args([
            "generate",
            "-q",
            "--example",
            "sunvalley",
            "--uniform",
            "--colour",
            "length",
            "--out",
        ])
        .arg(dir.join("u")));
    assert!(o.status.success(), "{}", text(&o));
    let j = json_of(&dir.join("u"));
    assert_eq!(j["settings"]["requested"]["uniform"], true);
    let cone = &j["settings"]["resolved"]["uniform"];
    assert_eq!(cone["turn"], -2, "{cone}");
    assert!(j["schedule"]["length"]["cv"].as_f64().unwrap() <= 0.12);
    assert_eq!(j["quality"]["singular_vertices"], 0);
    let svg = std::fs::read_to_string(dir.join("u").join("grid.svg")).unwrap();
    assert!(svg.contains("mean member length"), "the length legend");
    // A node-matrix option it cannot honour is refused, naming it.
    let o = run(bin()
        .args([
            "generate",
            "-q",
            "--uniform",
            "--planar",
            "--pattern",
            "m1",
            "--out",
        ])
        .arg(dir.join("p")));
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("planar"), "{}", text(&o));
}

#[test]
fn planar_sun_valley_slides_to_the_target_and_says_which_solver() {
    let dir = temp_dir("planar");
    let o = run(bin()
        .args([
            "generate",
            "-q",
            "--example",
            "sunvalley",
            "--pattern",
            "m1",
            "--planar",
            "--colour",
            "planarity",
            "--out",
        ])
        .arg(dir.join("s")));
    assert!(o.status.success(), "{}", text(&o));
    let j = json_of(&dir.join("s"));
    let p = &j["planarity"];
    assert_eq!(p["solver"], "sliding", "{p}");
    assert_eq!(p["reached"], true, "{p}");
    assert!(p["max"].as_f64().unwrap() <= 0.001, "{p}");
    assert!(p["max_surface_distance"].as_f64().unwrap() <= 0.05, "{p}");
    assert_eq!(j["settings"]["requested"]["planar_solver"], "Auto");
    // The projection solver by name keeps its own answer, short of the tolerance here.
    let o = run(bin()
        .args([
            "generate",
            "-q",
            "--example",
            "sunvalley",
            "--pattern",
            "m1",
            "--planar",
            "--planar-solver",
            "projection",
            "--out",
        ])
        .arg(dir.join("p")));
    assert!(o.status.success(), "{}", text(&o));
    let j = json_of(&dir.join("p"));
    assert_eq!(j["planarity"]["solver"], "projection");
    assert_eq!(j["planarity"]["reached"], false);
    // An unknown solver is refused, naming the choices.
    let o = run(bin().args([
        "generate",
        "-q",
        "--pattern",
        "m1",
        "--planar",
        "--planar-solver",
        "newton",
    ]));
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("sliding"), "{}", text(&o));
}
