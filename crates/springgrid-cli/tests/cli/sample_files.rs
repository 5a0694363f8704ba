//! The sample input files under `examples/data/` (see its README): each is what
//! `springgrid example` writes today, and `springgrid generate` grids each as the README
//! there says.

use std::path::{Path, PathBuf};

use super::{bin, json_of, run, temp_dir, text};

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/data")
}

/// File -> the `springgrid example` arguments that write it (and its trims beside it).
const EXPORTED: &[(&str, &[&str])] = &[
    ("patch.obj", &["patch", "--nu", "30", "--nv", "20"]),
    ("waist.ply", &["waist", "--nu", "40", "--nv", "16"]),
    ("sunvalley.obj", &["sunvalley", "--nu", "48", "--nv", "12"]),
    ("three-sided.obj", &["three-sided", "--nu", "24"]),
    (
        "patch-hole.obj",
        &["patch-hole", "--nu", "30", "--nv", "20"],
    ),
];

#[test]
fn sample_files_are_current_and_grid() {
    let dir = temp_dir("sample-files");
    for (file, args) in EXPORTED {
        let fresh = dir.join(file);
        let o = run(bin().arg("example").args(*args).arg("--out").arg(&fresh));
        assert!(o.status.success(), "{file}: {}", text(&o));
        for name in [file.to_string(), file.replace(".obj", "-trims.obj")] {
            let (want, got) = (data().join(&name), dir.join(&name));
            if !got.exists() {
                continue;
            }
            assert_eq!(
                std::fs::read(&want).unwrap_or_default(),
                std::fs::read(&got).unwrap(),
                "examples/data/{name} is stale: rewrite it with `springgrid example {} --out \
                 examples/data/{file}`",
                args.join(" ")
            );
        }
    }
    // Each file grids as the README says (coarse counts keep the test fast).
    let cases: &[(&str, &[&str], &str)] = &[
        ("patch.obj", &[], "Patch"),
        ("waist.ply", &["--pattern", "m1"], "Patch"),
        ("sunvalley.obj", &[], "Ring"),
        ("three-sided.obj", &[], "ThreeSided"),
        (
            "patch-hole.obj",
            &["--trims", "patch-hole-trims.obj"],
            "Patch",
        ),
        ("patch.obj", &["--anchors", "patch-anchors.json"], "Patch"),
    ];
    let mut nodes = Vec::new();
    for (file, extra, topology) in cases {
        let out = dir.join(format!("grid-{}", nodes.len()));
        let mut cmd = bin();
        cmd.arg("generate")
            .arg(data().join(file))
            .args(["--n", "12", "--m", "12", "--quiet"]);
        for a in *extra {
            let p = data().join(a);
            cmd.arg(if p.exists() {
                p.into_os_string()
            } else {
                a.into()
            });
        }
        let o = run(cmd.arg("--out").arg(&out));
        assert!(o.status.success(), "{file} {extra:?}: {}", text(&o));
        let j = json_of(&out);
        nodes.push(j["nodes"].as_array().unwrap().len());
        assert!(nodes[nodes.len() - 1] > 100, "{file}");
        let resolved = j["settings"]["resolved"]["topology"].as_str().unwrap_or("");
        assert_eq!(resolved, *topology, "{file}: {}", j["settings"]);
    }
    // The hole removed part of the patch's grid (same surface, same counts).
    assert!(nodes[4] < nodes[0], "{nodes:?}");
}
