//! The four boundary sides of a patch (paper section 5.1, Fig. 13(a)): the boundary loop cut
//! at four corners, given by the user or detected as the loop's four sharpest turns.

use std::fmt;

use crate::surface_mesh::SurfaceMesh;
use crate::tolerance;

/// How the four corners of a patch are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum CornerSpec {
    /// The four boundary vertices with the sharpest turning angle (smallest angle sum),
    /// kept apart from one another.
    #[default]
    Auto,
    /// Four boundary vertex indices, in any order.
    Vertices([u32; 4]),
    /// A grouping of the boundary curves into four sides (paper 7.2, Figs. 22-26): the
    /// boundary's curve vertices (see [`curve_vertices`]) cut it into curves, numbered in
    /// loop order from the loop's start; side `k` takes `counts[k]` consecutive curves, and
    /// corner 0 is curve vertex `first`. The counts must add up to the number of curves.
    Grouped {
        /// Curves per side, each at least 1.
        counts: [u32; 4],
        /// The curve vertex that is corner 0.
        first: u32,
    },
}

/// What is wrong with the requested sides.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SidesError {
    /// A patch needs exactly one boundary loop.
    WrongBoundaryLoopCount { found: usize, expected: usize },
    /// A corner is not a boundary vertex.
    CornerNotOnBoundary { vertex: u32 },
    /// Two corners are the same vertex.
    RepeatedCorner { vertex: u32 },
    /// The boundary loop is too short to make four sides.
    TooFewBoundaryVertices { found: usize },
    /// A side grouping that does not give four sides of the boundary's curves.
    BadGrouping {
        curves: usize,
        counts: [u32; 4],
        first: u32,
    },
}

impl fmt::Display for SidesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::WrongBoundaryLoopCount { found, expected } => write!(
                f,
                "the surface has {found} boundary loops but a {} needs exactly {expected}",
                if *expected == 1 {
                    "four-sided patch"
                } else {
                    "ringed surface"
                }
            ),
            Self::CornerNotOnBoundary { vertex } => write!(
                f,
                "corner vertex {vertex} is not on the boundary loop: name four boundary vertices or use auto corners"
            ),
            Self::RepeatedCorner { vertex } => {
                write!(
                    f,
                    "corner vertex {vertex} is given twice: name four different boundary vertices"
                )
            }
            Self::TooFewBoundaryVertices { found } => write!(
                f,
                "the boundary loop has only {found} vertices: four sides need at least 4 (refine the mesh)"
            ),
            Self::BadGrouping {
                curves,
                counts,
                first,
            } => write!(
                f,
                "the side grouping {}+{}+{}+{} from curve {first} does not make four sides of the \
                 boundary's {curves} curves: give four counts, each at least 1, adding up to {curves}, \
                 and a first curve below {curves}",
                counts[0], counts[1], counts[2], counts[3]
            ),
        }
    }
}

impl std::error::Error for SidesError {}

/// The boundary loop of a patch cut into four sides.
///
/// `sides[k]` runs along the loop from corner `k` to corner `k+1` (both included), so sides
/// 0 and 2 are one opposite pair and sides 1 and 3 the other. Side 2 and side 3 run against
/// sides 0 and 1; [`PatchSides::side_forward`] gives them in matching direction.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct PatchSides {
    /// The four corner vertices, in loop order.
    pub corners: [u32; 4],
    /// The four sides, each a chain of vertex indices from corner `k` to corner `k+1`.
    pub sides: [Vec<u32>; 4],
    /// Curve vertices inside a side (where merged boundary curves meet, paper 7.2): the grid
    /// holds its nearest boundary node on each by a point constraint.
    pub merged: Vec<u32>,
}

impl PatchSides {
    /// Cuts the single boundary loop of `mesh` at the given or detected corners.
    ///
    /// # Errors
    /// [`SidesError`] when the mesh has not exactly one loop, or a corner is off the loop.
    pub fn new(mesh: &SurfaceMesh, corners: CornerSpec) -> Result<Self, SidesError> {
        let loops = mesh.boundary_loops();
        if loops.len() != 1 {
            return Err(SidesError::WrongBoundaryLoopCount {
                found: loops.len(),
                expected: 1,
            });
        }
        let lp = &loops[0];
        if lp.len() < 4 {
            return Err(SidesError::TooFewBoundaryVertices { found: lp.len() });
        }
        let mut at: Vec<usize> = match corners {
            CornerSpec::Vertices(vs) => {
                let mut at = Vec::with_capacity(4);
                for (k, &v) in vs.iter().enumerate() {
                    if vs[..k].contains(&v) {
                        return Err(SidesError::RepeatedCorner { vertex: v });
                    }
                    let i = lp
                        .iter()
                        .position(|&w| w == v)
                        .ok_or(SidesError::CornerNotOnBoundary { vertex: v })?;
                    at.push(i);
                }
                // Keep the user's first corner first, the rest in loop order after it.
                let first = at[0];
                at.sort_by_key(|&i| (i + lp.len() - first) % lp.len());
                at
            }
            CornerSpec::Auto => detect_corners(mesh, lp),
            CornerSpec::Grouped { counts, first } => {
                let curves = curve_vertices(mesh);
                let total: u64 = counts.iter().map(|&c| u64::from(c)).sum();
                if curves.len() < 4
                    || counts.contains(&0)
                    || total != curves.len() as u64
                    || first as usize >= curves.len()
                {
                    return Err(SidesError::BadGrouping {
                        curves: curves.len(),
                        counts,
                        first,
                    });
                }
                let mut k = first as usize;
                let mut at = Vec::with_capacity(4);
                for &c in &counts {
                    let v = curves[k % curves.len()];
                    at.push(lp.iter().position(|&w| w == v).unwrap_or(0));
                    k += c as usize;
                }
                at
            }
        };
        if at.len() != 4 {
            at.truncate(4);
        }
        let corners = [lp[at[0]], lp[at[1]], lp[at[2]], lp[at[3]]];
        let sides = std::array::from_fn(|k| {
            let (s, e) = (at[k], at[(k + 1) % 4]);
            let mut side = Vec::new();
            let mut i = s;
            loop {
                side.push(lp[i]);
                if i == e {
                    break;
                }
                i = (i + 1) % lp.len();
            }
            side
        });
        let merged = curve_vertices(mesh)
            .into_iter()
            .filter(|v| !corners.contains(v))
            .collect();
        Ok(Self {
            corners,
            sides,
            merged,
        })
    }

    /// Side `k` oriented so that opposite sides run the same way: sides 0 and 1 as stored,
    /// sides 2 and 3 reversed. Side 0 and forward side 2 both start on side 3.
    pub fn side_forward(&self, k: usize) -> Vec<u32> {
        let mut s = self.sides[k].clone();
        if k >= 2 {
            s.reverse();
        }
        s
    }
}

/// The curve vertices of a single-loop boundary, in loop order from its start: where the
/// boundary turns by more than [`tolerance::CURVE_VERTEX_TURN`] (a kink between two
/// boundary curves, or a corner).
pub fn curve_vertices(mesh: &SurfaceMesh) -> Vec<u32> {
    let sums = mesh.angle_sums();
    mesh.boundary_loops()
        .first()
        .map(|lp| {
            lp.iter()
                .copied()
                .filter(|&v| {
                    (sums[v as usize] - std::f64::consts::PI).abs() > tolerance::CURVE_VERTEX_TURN
                })
                .collect()
        })
        .unwrap_or_default()
}

/// Indices into `lp` of the four sharpest corners, in loop order.
fn detect_corners(mesh: &SurfaceMesh, lp: &[u32]) -> Vec<usize> {
    let sums = mesh.angle_sums();
    let n = lp.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| sums[lp[a] as usize].total_cmp(&sums[lp[b] as usize]));
    // Keep corners at least an eighth of the loop apart so one rounded corner spread over a
    // few vertices is not taken twice.
    let gap = (n / 8).max(1);
    let mut chosen: Vec<usize> = Vec::with_capacity(4);
    for &i in &order {
        if chosen.iter().all(|&c| {
            let d = (i + n - c) % n;
            d.min(n - d) >= gap
        }) {
            chosen.push(i);
            if chosen.len() == 4 {
                break;
            }
        }
    }
    chosen.sort_unstable();
    chosen
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn rect(nx: usize, ny: usize) -> SurfaceMesh {
        let mut p = Vec::new();
        for j in 0..=ny {
            for i in 0..=nx {
                p.push(DVec3::new(i as f64 * 2.0, j as f64, 0.0));
            }
        }
        let mut t = Vec::new();
        let w = (nx + 1) as u32;
        for j in 0..ny as u32 {
            for i in 0..nx as u32 {
                let a = j * w + i;
                t.push([a, a + 1, a + w + 1]);
                t.push([a, a + w + 1, a + w]);
            }
        }
        SurfaceMesh::new(p, t).unwrap()
    }

    #[test]
    fn auto_corners_of_a_rectangle() {
        let m = rect(6, 4);
        let s = PatchSides::new(&m, CornerSpec::Auto).unwrap();
        let mut c = s.corners;
        c.sort_unstable();
        assert_eq!(c, [0, 6, 28, 34]);
        let lens: Vec<usize> = s.sides.iter().map(Vec::len).collect();
        assert_eq!(lens.iter().sum::<usize>(), 20 + 4);
        assert!(lens.iter().all(|&l| l == 7 || l == 5));
    }

    #[test]
    fn given_corners_start_at_the_first() {
        let m = rect(6, 4);
        let s = PatchSides::new(&m, CornerSpec::Vertices([34, 0, 6, 28])).unwrap();
        assert_eq!(s.corners[0], 34);
        assert_eq!(s.sides[0].first(), Some(&34));
        assert_eq!(s.sides[3].last(), Some(&34));
        let f2 = s.side_forward(2);
        assert_eq!(
            f2.first(),
            s.sides[3]
                .last()
                .map(|_| &s.corners[0])
                .and(Some(&s.corners[3]))
        );
    }

    /// A rectangle whose bottom side has a kink at vertex 3 (pushed down) and whose top side
    /// has one at vertex 31: six boundary curves.
    fn kinked(nx: usize, ny: usize) -> SurfaceMesh {
        let m = rect(nx, ny);
        let mut p = m.positions().to_vec();
        for i in 0..=nx {
            let tent = 1.0 - (i as f64 - 3.0).abs() / 3.0;
            p[i].y -= 1.5 * tent;
            let top = ny * (nx + 1) + i;
            p[top].y += 1.2 * (1.0 - (i as f64 - 3.0).abs() / 3.0);
        }
        SurfaceMesh::new(p, m.triangles().to_vec()).unwrap()
    }

    #[test]
    fn merged_sides_and_groupings() {
        let m = kinked(6, 4);
        assert_eq!(curve_vertices(&m), vec![0, 3, 6, 34, 31, 28]);
        // Auto corners are the four right angles; the kinks are merged vertices.
        let s = PatchSides::new(&m, CornerSpec::Auto).unwrap();
        let mut c = s.corners;
        c.sort_unstable();
        assert_eq!(c, [0, 6, 28, 34]);
        let mut merged = s.merged.clone();
        merged.sort_unstable();
        assert_eq!(merged, vec![3, 31]);
        // Grouping 2 + 1 + 2 + 1 from curve 0: the same sides.
        let g = PatchSides::new(
            &m,
            CornerSpec::Grouped {
                counts: [2, 1, 2, 1],
                first: 0,
            },
        )
        .unwrap();
        assert_eq!(g.corners, [0, 6, 34, 28]);
        // 1 + 2 + 1 + 2 from curve 0 puts corners on the kinks instead.
        let g = PatchSides::new(
            &m,
            CornerSpec::Grouped {
                counts: [1, 2, 1, 2],
                first: 0,
            },
        )
        .unwrap();
        assert_eq!(g.corners, [0, 3, 34, 31]);
        let mut merged = g.merged.clone();
        merged.sort_unstable();
        assert_eq!(merged, vec![6, 28]);
        for bad in [([2, 1, 2, 2], 0), ([2, 1, 3, 0], 0), ([2, 1, 2, 1], 6)] {
            let err = PatchSides::new(
                &m,
                CornerSpec::Grouped {
                    counts: bad.0,
                    first: bad.1,
                },
            )
            .unwrap_err();
            assert!(
                matches!(err, SidesError::BadGrouping { curves: 6, .. }),
                "{err}"
            );
            assert!(err.to_string().contains("adding up to 6"));
        }
    }

    #[test]
    fn corner_errors() {
        let m = rect(3, 3);
        assert_eq!(
            PatchSides::new(&m, CornerSpec::Vertices([0, 3, 5, 12])).unwrap_err(),
            SidesError::CornerNotOnBoundary { vertex: 5 }
        );
        assert_eq!(
            PatchSides::new(&m, CornerSpec::Vertices([0, 3, 3, 12])).unwrap_err(),
            SidesError::RepeatedCorner { vertex: 3 }
        );
    }
}
