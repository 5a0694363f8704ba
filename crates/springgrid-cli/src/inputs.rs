//! Trim curves and anchors from files, as a Rhino user exports them: OBJ polylines and points,
//! or JSON.

use std::path::Path;

use serde_json::Value;
use springgrid::{Anchor, DVec3, Trim, TrimKind};
use springgrid_io::{read_points_obj, read_polylines_obj};

fn is_json(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

fn read_json(path: &Path) -> Result<Value, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: not valid JSON: {e}", path.display()))
}

fn point(v: &Value, what: &str) -> Result<DVec3, String> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 3)
        .ok_or_else(|| format!("{what}: a point is [x, y, z], not {v}"))?;
    let c: Vec<f64> = a
        .iter()
        .map(|x| {
            x.as_f64()
                .ok_or_else(|| format!("{what}: {x} is not a number"))
        })
        .collect::<Result<_, _>>()?;
    Ok(DVec3::new(c[0], c[1], c[2]))
}

fn loops(v: &Value, what: &str) -> Result<Vec<Vec<DVec3>>, String> {
    v.as_array()
        .ok_or_else(|| format!("{what}: expected a list of loops"))?
        .iter()
        .enumerate()
        .map(|(i, l)| {
            l.as_array()
                .ok_or_else(|| format!("{what}: loop {i} is not a list of points"))?
                .iter()
                .map(|p| point(p, &format!("{what}, loop {i}")))
                .collect()
        })
        .collect()
}

/// Trim loops from `path`: OBJ `l` elements (each a closed loop, all of kind `kind`), or
/// JSON: a list of loops (of kind `kind`) or `{"holes": [...], "outlines": [...]}`.
pub fn read_trims(path: &Path, kind: TrimKind) -> Result<Vec<Trim>, String> {
    if !is_json(path) {
        let lines = read_polylines_obj(path).map_err(|e| e.to_string())?;
        return Ok(lines
            .into_iter()
            .map(|points| Trim { points, kind })
            .collect());
    }
    let what = path.display().to_string();
    let v = read_json(path)?;
    let mut out = Vec::new();
    match &v {
        Value::Array(_) => {
            out.extend(
                loops(&v, &what)?
                    .into_iter()
                    .map(|points| Trim { points, kind }),
            );
        }
        Value::Object(map) => {
            for (key, k) in [("holes", TrimKind::Hole), ("outlines", TrimKind::Outline)] {
                if let Some(l) = map.get(key) {
                    out.extend(
                        loops(l, &format!("{what}, \"{key}\""))?
                            .into_iter()
                            .map(|points| Trim { points, kind: k }),
                    );
                }
            }
            if let Some(other) = map.keys().find(|k| *k != "holes" && *k != "outlines") {
                return Err(format!(
                    "{what}: unknown key \"{other}\" (use \"holes\" and \"outlines\")"
                ));
            }
        }
        _ => return Err(format!("{what}: expected a list of loops or an object")),
    }
    if out.is_empty() {
        return Err(format!("{what}: no trim loop"));
    }
    Ok(out)
}

/// Anchors from `path`: OBJ points (`p` elements, or every `v`), or JSON: a list of
/// `[x, y, z]` or of `{"point": [x, y, z], "node": [row, col]}` (`node` optional).
pub fn read_anchors(path: &Path) -> Result<Vec<Anchor>, String> {
    if !is_json(path) {
        let pts = read_points_obj(path).map_err(|e| e.to_string())?;
        return Ok(pts
            .into_iter()
            .map(|point| Anchor { point, node: None })
            .collect());
    }
    let what = path.display().to_string();
    let v = read_json(path)?;
    let list = v
        .as_array()
        .ok_or_else(|| format!("{what}: expected a list of anchors"))?;
    list.iter()
        .enumerate()
        .map(|(i, a)| {
            let here = format!("{what}, anchor {i}");
            if a.is_array() {
                return Ok(Anchor {
                    point: point(a, &here)?,
                    node: None,
                });
            }
            let p = a
                .get("point")
                .ok_or_else(|| format!("{here}: needs \"point\": [x, y, z]"))?;
            let node = match a.get("node") {
                None | Some(Value::Null) => None,
                Some(n) => {
                    let rc = n
                        .as_array()
                        .filter(|rc| rc.len() == 2)
                        .and_then(|rc| Some((rc[0].as_u64()? as u32, rc[1].as_u64()? as u32)))
                        .ok_or_else(|| format!("{here}: \"node\" is [row, col], not {n}"))?;
                    Some(rc)
                }
            };
            Ok(Anchor {
                point: point(p, &here)?,
                node,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str, body: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("sg-cli-inputs-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, body).unwrap();
        p
    }

    #[test]
    fn trims_from_json_and_obj() {
        let p = tmp(
            "t.json",
            r#"{"holes": [[[0,0,0],[1,0,0],[0,1,0]]], "outlines": [[[0,0,0],[5,0,0],[5,5,0],[0,5,0]]]}"#,
        );
        let t = read_trims(&p, TrimKind::Hole).unwrap();
        assert_eq!(t.len(), 2);
        assert_eq!((t[0].kind, t[1].kind), (TrimKind::Hole, TrimKind::Outline));
        assert_eq!(t[1].points[2], DVec3::new(5.0, 5.0, 0.0));
        let p = tmp("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3 1\n");
        let t = read_trims(&p, TrimKind::Outline).unwrap();
        assert_eq!(
            (t.len(), t[0].kind, t[0].points.len()),
            (1, TrimKind::Outline, 4)
        );
        let bad = tmp("b.json", r#"{"holes": [[[0,0]]]}"#);
        assert!(
            read_trims(&bad, TrimKind::Hole)
                .unwrap_err()
                .contains("[x, y, z]")
        );
        let bad = tmp("c.json", r#"{"hole": []}"#);
        assert!(
            read_trims(&bad, TrimKind::Hole)
                .unwrap_err()
                .contains("unknown key")
        );
    }

    #[test]
    fn anchors_from_json_and_obj() {
        let p = tmp(
            "anchors.json",
            r#"[[1,2,3], {"point": [4,5,6], "node": [2, 7]}]"#,
        );
        let a = read_anchors(&p).unwrap();
        assert_eq!(a[0].node, None);
        assert_eq!(a[1].node, Some((2, 7)));
        assert_eq!(a[1].point, DVec3::new(4.0, 5.0, 6.0));
        let p = tmp("anchors.obj", "v 1 2 3\nv 4 5 6\np 2\n");
        assert_eq!(read_anchors(&p).unwrap().len(), 1);
        let bad = tmp("anchor-bad.json", r#"[{"node": [1, 2]}]"#);
        assert!(read_anchors(&bad).unwrap_err().contains("\"point\""));
    }
}
