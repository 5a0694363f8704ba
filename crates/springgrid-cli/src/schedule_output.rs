//! What `generate` writes of the member and node schedule: the `schedule` object of
//! `grid.json`, `schedule.csv` (one row per member), `nodes.csv` (one row per node) and
//! `lengths.svg` (the member-length histogram).

use std::fmt::Write as _;
use std::fs;
use std::path::Path;

use serde::Serialize;
use springgrid::Schedule;
use springgrid::scheduling::{Histogram, Stats};
use springgrid_io::histogram_svg;

/// Distinct lengths at one tolerance, as `grid.json` lists them.
#[derive(Debug, Serialize)]
pub struct DistinctJson {
    /// Model units.
    tolerance: f64,
    /// Number of length groups (greedy clustering of the sorted lengths).
    distinct: usize,
    /// `[min, max, members]` of each group, shortest first.
    groups: Vec<(f64, f64, usize)>,
}

/// The `schedule` object of `grid.json`. Per-member rows are in `schedule.csv`.
#[derive(Debug, Serialize)]
pub struct ScheduleJson<'a> {
    member_count: usize,
    length: &'a Stats,
    length_histogram: &'a Histogram,
    distinct_lengths: Vec<DistinctJson>,
    /// `valence_counts[k]`: nodes with `k` members.
    valence_counts: &'a [usize],
    /// Angles between consecutive members (cell corners), degrees.
    angle: &'a Stats,
    angle_histogram: &'a Histogram,
    /// Smallest angle at each node, degrees; null for a node no cell uses.
    node_min_angle: &'a [Option<f64>],
    area: &'a Stats,
    total_area: f64,
    cell_area: &'a [f64],
    /// Quads only: distance between the diagonals over their mean length.
    planarity: &'a Stats,
    cell_planarity: &'a [Option<f64>],
}

impl<'a> From<&'a Schedule> for ScheduleJson<'a> {
    fn from(s: &'a Schedule) -> Self {
        Self {
            member_count: s.members.len(),
            length: &s.length,
            length_histogram: &s.length_histogram,
            distinct_lengths: s
                .length_groups
                .iter()
                .map(|g| DistinctJson {
                    tolerance: g.tolerance,
                    distinct: g.count(),
                    groups: g.groups.iter().map(|g| (g.min, g.max, g.members)).collect(),
                })
                .collect(),
            valence_counts: &s.valence_counts,
            angle: &s.angle,
            angle_histogram: &s.angle_histogram,
            node_min_angle: &s.node_min_angle,
            area: &s.area,
            total_area: s.total_area,
            cell_area: &s.cell_area,
            planarity: &s.planarity,
            cell_planarity: &s.cell_planarity,
        }
    }
}

/// `schedule.csv`: `member,node_a,node_b,length,group_<tol>...`, one row per member, the
/// group ids (shortest group 0) at each tolerance.
pub fn members_csv(s: &Schedule) -> String {
    let mut out = String::with_capacity(48 * s.members.len() + 64);
    out.push_str("member,node_a,node_b,length");
    for g in &s.length_groups {
        let _ = write!(out, ",group_{}", g.tolerance);
    }
    out.push('\n');
    for (m, (&(a, b), l)) in s.members.iter().zip(&s.member_length).enumerate() {
        let _ = write!(out, "{m},{a},{b},{l:?}");
        for g in &s.length_groups {
            let _ = write!(out, ",{}", g.member_group[m]);
        }
        out.push('\n');
    }
    out
}

/// `nodes.csv`: `node,x,y,z,valence,min_angle_deg`, one row per node; the angle is empty
/// for a node no cell uses.
pub fn nodes_csv(s: &Schedule, nodes: &[springgrid::DVec3]) -> String {
    let mut out = String::with_capacity(64 * nodes.len() + 48);
    out.push_str("node,x,y,z,valence,min_angle_deg\n");
    for (v, p) in nodes.iter().enumerate() {
        let _ = write!(
            out,
            "{v},{:?},{:?},{:?},{},",
            p.x, p.y, p.z, s.node_valence[v]
        );
        if let Some(a) = s.node_min_angle[v] {
            let _ = write!(out, "{a:?}");
        }
        out.push('\n');
    }
    out
}

/// One line for the terminal.
pub fn summary_line(s: &Schedule) -> String {
    let f = |x: Option<f64>, d: usize| x.map_or_else(|| "-".into(), |x| format!("{x:.d$}"));
    let distinct: Vec<String> = s
        .length_groups
        .iter()
        .map(|g| format!("{} at {}", g.count(), g.tolerance))
        .collect();
    format!(
        "schedule: {} members, length {}..{} (mean {}, cv {}), distinct lengths {}; min angle {} deg; max quad planarity {}",
        s.members.len(),
        f(s.length.min, 3),
        f(s.length.max, 3),
        f(s.length.mean, 3),
        f(s.length.cv, 3),
        if distinct.is_empty() {
            "-".into()
        } else {
            distinct.join(", ")
        },
        f(s.angle.min, 1),
        f(s.planarity.max, 4),
    )
}

/// Writes `schedule.csv`, `nodes.csv` and `lengths.svg` into `dir`.
pub fn write_schedule(
    dir: &Path,
    s: &Schedule,
    nodes: &[springgrid::DVec3],
    title: &str,
) -> Result<(), String> {
    let write = |name: &str, text: String| {
        let path = dir.join(name);
        fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    };
    write("schedule.csv", members_csv(s))?;
    write("nodes.csv", nodes_csv(s, nodes))?;
    let h = &s.length_histogram;
    write(
        "lengths.svg",
        histogram_svg(&h.counts, h.lo, h.hi, title, "model units"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid::{DVec3, NodeMatrix, ScheduleOptions};

    fn square() -> (springgrid::Grid, Schedule) {
        let positions = (0..4)
            .map(|i| DVec3::new((i % 2) as f64, (i / 2) as f64 * 1.003, 0.0))
            .collect();
        let grid = NodeMatrix {
            rows: 2,
            cols: 2,
            periodic: false,
            positions,
        }
        .quad_grid();
        let s = springgrid::scheduling::schedule(&grid, &ScheduleOptions::DEFAULT).unwrap();
        (grid, s)
    }

    #[test]
    fn one_csv_row_per_member_with_its_groups() {
        let (_, s) = square();
        let csv = members_csv(&s);
        let rows: Vec<&str> = csv.lines().collect();
        assert_eq!(
            rows[0],
            "member,node_a,node_b,length,group_0.001,group_0.005"
        );
        // Members (0,1) 1.0, (0,2) 1.003, (1,3) 1.003, (2,3) 1.0.
        assert_eq!(rows[1], "0,0,1,1.0,0,0");
        assert_eq!(rows[2], "1,0,2,1.003,1,0");
        assert_eq!(rows.len(), 5);
    }

    #[test]
    fn one_csv_row_per_node() {
        let (grid, s) = square();
        let csv = nodes_csv(&s, &grid.nodes);
        assert_eq!(csv.lines().count(), 5);
        assert_eq!(csv.lines().nth(1), Some("0,0.0,0.0,0.0,2,90.0"));
    }
}
