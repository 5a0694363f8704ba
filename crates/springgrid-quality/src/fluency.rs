//! Fluency index of interior vertices (paper section 8.2, Eqs. 25-27): how straight the grid
//! lines run through a vertex (`σ`, opposite edges at 180°) and how evenly the angles around it
//! repeat (`τ`, opposite angles equal).

use serde::{Deserialize, Serialize};
use springgrid_geometry::{DVec3, Grid};

use crate::fan::{FanShape, VertexFans};

/// The fluency of one regular interior vertex, Eqs. (25-27). Angles in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VertexFluency {
    /// `σ_i`, Eq. (25): RMS of `β_{j,j+r} − 180°` over the `r` pairs of opposite edges, degrees.
    pub sigma: f64,
    /// `τ_i`, Eq. (26): RMS of `β_j − β_{j+r}` over the `r` pairs of opposite angles, degrees.
    pub tau: f64,
    /// `δ_i = √(σ_i² + τ_i²)`, Eq. (27), degrees. 0 at an ideal vertex; smaller is more fluent.
    pub delta: f64,
    /// Number of edges at the vertex, `d`: 6 (triangular pattern) or 4 (quadrilateral).
    pub valence: usize,
}

/// What the fluency index can say about one node.
///
/// Only [`VertexClass::Regular`] vertices get a [`VertexFluency`]; the others are reported so
/// that a caller can see why a node was left out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VertexClass {
    /// Named by no cell (or only by cells that name missing nodes).
    Isolated,
    /// Its cells form one open fan: the vertex lies on the grid boundary or a hole.
    Boundary,
    /// Not evaluable: its cells are neither one closed fan nor one open fan (two fans meeting at
    /// the vertex, an edge shared by three cells), or one of its cells repeats a node or names a
    /// missing or non-finite node.
    NonManifold,
    /// Interior (closed fan) whose valence is not the regular valence of its own cells (see
    /// [`regular_valence`]): a valence-4 or valence-5 vertex of a triangular grid, a valence-6
    /// vertex among quadrilaterals, a mixed fan of the wrong valence. Counted in
    /// [`crate::QualityReport::singular_vertices`], excluded from the mean `δ`.
    Singular {
        /// Number of edges at the vertex.
        valence: usize,
    },
    /// Interior with its regular valence ([`regular_valence`]), but an edge is
    /// shorter than [`springgrid_geometry::tolerance::COINCIDENT_RELATIVE`] times the mean edge
    /// length, so its angles are undefined.
    Degenerate {
        /// Number of edges at the vertex.
        valence: usize,
    },
    /// Interior with its regular valence (6 among triangles, 4 among quadrilaterals, see
    /// [`regular_valence`]) and a fluency index.
    Regular,
}

impl VertexClass {
    /// Whether the vertex's fan closes (singular, degenerate or regular).
    pub fn is_interior(&self) -> bool {
        matches!(
            self,
            Self::Singular { .. } | Self::Degenerate { .. } | Self::Regular
        )
    }
}

/// Fluency of a vertex from its edge vectors `E_1 … E_d` in cyclic order (either direction,
/// any starting edge: the result is the same), Eqs. (25-27).
///
/// `edges` are 3D vectors from the vertex to its neighbours, model units. Angles are the 3D
/// angles between edge vectors, in `[0°, 180°]`, measured with `atan2(|a × b|, a · b)`, which
/// stays accurate near 180° where `acos` loses half the digits. With `r = d / 2`:
/// `β_j = ∠(E_j, E_{j+1})` (cyclic) and `β_{j,j+r} = ∠(E_j, E_{j+r})`.
///
/// `None` when `d` is not 4 or 6, or an edge is zero or non-finite. Cost `O(d)`.
///
/// ```
/// use springgrid_quality::vertex_fluency;
/// use springgrid_geometry::DVec3;
/// // The cross of a square lattice is ideal.
/// let f = vertex_fluency(&[DVec3::X, DVec3::Y, -DVec3::X, -DVec3::Y]).unwrap();
/// assert!(f.delta.abs() < 1e-12);
/// ```
pub fn vertex_fluency(edges: &[DVec3]) -> Option<VertexFluency> {
    let d = edges.len();
    if !(d == 4 || d == 6) || edges.iter().any(|e| !e.is_finite() || *e == DVec3::ZERO) {
        return None;
    }
    let r = d / 2;
    let angle = |j: usize, k: usize| angle_deg(edges[j % d], edges[k % d]);
    let mut sigma2 = 0.0;
    let mut tau2 = 0.0;
    for j in 0..r {
        // Eq. (25): opposite edges E_j, E_{j+r} should be straight.
        let s = angle(j, j + r) - 180.0;
        sigma2 += s * s;
        // Eq. (26): opposite angles β_j = ∠(E_j, E_{j+1}) and β_{j+r} should be equal.
        let t = angle(j, j + 1) - angle(j + r, j + r + 1);
        tau2 += t * t;
    }
    let sigma = (sigma2 / r as f64).sqrt();
    let tau = (tau2 / r as f64).sqrt();
    // Eq. (27)
    let delta = sigma.hypot(tau);
    Some(VertexFluency {
        sigma,
        tau,
        delta,
        valence: d,
    })
}

/// The regular valence `d` of an interior vertex whose closed fan has `triangles` triangles and
/// `quads` quadrilaterals, decided from the vertex's own cells: 6 for a fan of triangles only,
/// 4 for quadrilaterals only; `None` for no cells.
///
/// Section 8.2 defines Eqs. (25-27) for a structured grid, `d = 6` for a triangular grid and
/// `d = 4` for a quadrilateral one, so a vertex is evaluated only when its valence equals its
/// `d`; a valence-4 vertex among triangles is singular. A mixed fan (the boundary row of the
/// M2 diagrid, the seam between a triangle and a quad region) is judged by the ideal corner
/// angle of its cells, 60° for a triangle and 90° for a quadrilateral: `d` is the valence
/// whose ideal angle `360° / d` (60° or 90°) is nearer the fan's mean ideal corner angle
/// `(60° t + 90° q) / (t + q)`, which is 4 when `q >= t` (ties go to the quadrilaterals) and
/// 6 otherwise. So three quads and a triangle around a valence-4 vertex are regular, and the
/// 3.3.3.4.4 vertex of the elongated triangular tiling (valence 5, which Eqs. 25-27 cannot
/// pair) is singular, as is every vertex whose valence is not its `d`.
///
/// ```
/// use springgrid_quality::regular_valence;
/// assert_eq!(regular_valence(6, 0), Some(6));
/// assert_eq!(regular_valence(4, 0), Some(6)); // so a valence-4 triangle fan is singular
/// assert_eq!(regular_valence(0, 4), Some(4));
/// assert_eq!(regular_valence(1, 3), Some(4)); // the M2 diagrid's boundary row
/// assert_eq!(regular_valence(3, 2), Some(6)); // valence 5: singular
/// assert_eq!(regular_valence(0, 0), None);
/// ```
pub fn regular_valence(triangles: usize, quads: usize) -> Option<usize> {
    match (triangles, quads) {
        (0, 0) => None,
        (t, q) if q >= t => Some(4),
        _ => Some(6),
    }
}

/// The 3D angle between two vectors, degrees, in `[0, 180]`.
#[inline]
fn angle_deg(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
}

/// Classifies every node and evaluates the fluency of the regular interior ones: a closed fan
/// is [`VertexClass::Regular`] only when its valence is its [`regular_valence`].
///
/// `min_edge` is the length at or below which an edge counts as coincident (model units).
/// Cost `O(N + Σd) = O(N + C)`.
pub(crate) fn grid_fluency(
    grid: &Grid,
    fans: &VertexFans,
    min_edge: f64,
) -> (Vec<VertexClass>, Vec<Option<VertexFluency>>) {
    let n = grid.nodes.len();
    let mut class = Vec::with_capacity(n);
    let mut fluency = Vec::with_capacity(n);
    let mut edges = Vec::new();
    for v in 0..n {
        let (c, f) = match fans.shape[v] {
            FanShape::Unused => (VertexClass::Isolated, None),
            FanShape::Open => (VertexClass::Boundary, None),
            FanShape::Tangled => (VertexClass::NonManifold, None),
            FanShape::Closed => {
                let p = grid.nodes[v];
                edges.clear();
                edges.extend(fans.ring(v).iter().map(|&w| grid.nodes[w as usize] - p));
                let valence = edges.len();
                // A closed fan has one link per cell: `valence` cells, of which these triangles.
                let triangles = fans.triangles[v] as usize;
                let quads = valence.saturating_sub(triangles);
                if regular_valence(triangles, quads) != Some(valence) {
                    (VertexClass::Singular { valence }, None)
                } else if edges.iter().any(|e| e.length() <= min_edge) {
                    (VertexClass::Degenerate { valence }, None)
                } else {
                    match vertex_fluency(&edges) {
                        Some(f) => (VertexClass::Regular, Some(f)),
                        None => (VertexClass::Degenerate { valence }, None),
                    }
                }
            }
        };
        class.push(c);
        fluency.push(f);
    }
    (class, fluency)
}

#[cfg(test)]
mod tests {
    use super::*;

    const EPS: f64 = 1e-9;

    fn unit(deg: f64) -> DVec3 {
        let t = deg.to_radians();
        DVec3::new(t.cos(), t.sin(), 0.0)
    }

    #[test]
    fn ideal_hexagon_and_cross() {
        let hex: Vec<DVec3> = (0..6).map(|k| unit(60.0 * k as f64) * 2.5).collect();
        let f = vertex_fluency(&hex).unwrap();
        assert_eq!(f.valence, 6);
        assert!(f.sigma.abs() < EPS && f.tau.abs() < EPS && f.delta.abs() < EPS);
        let cross = [DVec3::X, DVec3::Y * 3.0, -DVec3::X, -DVec3::Y];
        assert!(vertex_fluency(&cross).unwrap().delta.abs() < EPS);
    }

    #[test]
    fn rejects_what_it_cannot_evaluate() {
        assert!(vertex_fluency(&[DVec3::X, DVec3::Y, -DVec3::X]).is_none());
        let five: Vec<DVec3> = (0..5).map(|k| unit(72.0 * k as f64)).collect();
        assert!(vertex_fluency(&five).is_none());
        assert!(vertex_fluency(&[DVec3::X, DVec3::ZERO, -DVec3::X, -DVec3::Y]).is_none());
        assert!(vertex_fluency(&[DVec3::X, DVec3::NAN, -DVec3::X, -DVec3::Y]).is_none());
    }

    #[test]
    fn rhombic_cross_by_hand() {
        // Edges at 0°, 60°, 180°, 240°: both pairs of opposite edges are straight (σ = 0), but the
        // angles run 60°, 120°, 60°, 120°, so opposite angles match (τ = 0): δ = 0. This is the
        // vertex of a lattice of rhombi, as fluent as a square lattice.
        let f = vertex_fluency(&[unit(0.0), unit(60.0), unit(180.0), unit(240.0)]).unwrap();
        assert!(f.delta.abs() < EPS);
        // Edges at 0°, 90°, 180°, 200°: β = 90, 90, 20, 160; β_13 = 180, β_24 = 110.
        // σ = √((0² + 70²)/2) = 70/√2; τ = √(((90−20)² + (90−160)²)/2) = 70; δ = √(70²/2 + 70²).
        let f = vertex_fluency(&[unit(0.0), unit(90.0), unit(180.0), unit(200.0)]).unwrap();
        assert!((f.sigma - 70.0 / 2f64.sqrt()).abs() < EPS);
        assert!((f.tau - 70.0).abs() < EPS);
        assert!((f.delta - (70.0f64 * 70.0 * 1.5).sqrt()).abs() < EPS);
    }

    #[test]
    fn start_and_direction_do_not_matter() {
        let e = [
            unit(3.0),
            unit(70.0),
            unit(115.0),
            unit(178.0),
            unit(250.0),
            unit(301.0),
        ];
        let f = vertex_fluency(&e).unwrap();
        for s in 0..6 {
            let mut rot: Vec<DVec3> = (0..6).map(|k| e[(k + s) % 6]).collect();
            let g = vertex_fluency(&rot).unwrap();
            assert!((f.delta - g.delta).abs() < EPS && (f.sigma - g.sigma).abs() < EPS);
            rot.reverse();
            let g = vertex_fluency(&rot).unwrap();
            assert!((f.delta - g.delta).abs() < EPS && (f.tau - g.tau).abs() < EPS);
        }
    }

    #[test]
    fn angle_is_accurate_near_180() {
        // acos would give an error near √ε ≈ 1e-8 rad here; atan2 keeps it to rounding.
        let a = DVec3::X;
        let b = DVec3::new(-1.0, 1e-9, 0.0);
        let expected = 180.0 - (1e-9f64).atan().to_degrees();
        assert!((angle_deg(a, b) - expected).abs() < 1e-12);
    }
}
