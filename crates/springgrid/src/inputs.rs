//! What a designer hands over besides the surface: trim curves (paper 7.3, 7.4) and anchors
//! (4.1.3), checked against the surface before anything runs.

use serde::{Deserialize, Serialize};
use springgrid_filter::{TrimKind, TrimLoop};
use springgrid_geometry::{DVec2, DVec3, Polyline, SurfaceIndex, SurfaceMesh, unwrap_near};

use crate::error::GridError;
use crate::plane::Plane;

/// A closed trim curve on the untrimmed surface: a hole (paper 7.3) or the outline to keep
/// (7.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trim {
    /// The loop's points on the surface, model units, at least 3; the last joins the first
    /// (repeating the first at the end is fine).
    pub points: Vec<DVec3>,
    /// Whether its inside is removed ([`TrimKind::Hole`]) or kept ([`TrimKind::Outline`]).
    pub kind: TrimKind,
}

impl Trim {
    /// A hole.
    pub fn hole(points: Vec<DVec3>) -> Self {
        Self {
            points,
            kind: TrimKind::Hole,
        }
    }
    /// An outline.
    pub fn outline(points: Vec<DVec3>) -> Self {
        Self {
            points,
            kind: TrimKind::Outline,
        }
    }

    /// The loop as a closed polyline (first point repeated at the end).
    pub fn closed_polyline(&self) -> Polyline {
        let mut p = self.points.clone();
        if p.first() != p.last() {
            p.push(p[0]);
        }
        Polyline::new(p)
    }

    /// The closed loop laid onto the surface mesh: every segment split into pieces of at most
    /// `spacing` and each point moved to its closest surface point, so that a node held on
    /// the trim is also on the surface (a chord between two surface points is not).
    pub fn draped_polyline(&self, surface: &SurfaceIndex, spacing: f64) -> Polyline {
        let closed = self.closed_polyline();
        let pts = closed.points();
        let mut out = Vec::with_capacity(pts.len() * 2);
        let mut hint = None;
        for w in pts.windows(2) {
            let pieces = ((w[0].distance(w[1]) / spacing).ceil() as usize).max(1);
            for k in 0..pieces {
                let sp = surface.closest_point(w[0].lerp(w[1], k as f64 / pieces as f64), hint);
                hint = Some(sp.triangle);
                out.push(sp.point);
            }
        }
        out.push(out[0]);
        Polyline::new(out)
    }
}

/// A point the nearest grid node (or a named node) is held on by a point constraint (Eq. 11).
/// With strict point constraints (the default) the node lands on it exactly.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Anchor {
    /// Where, model units; projected onto the surface.
    pub point: DVec3,
    /// The node-matrix `(row, column)` to hold, or `None` for the node nearest the point.
    pub node: Option<(u32, u32)>,
}

/// Inputs of [`crate::generate_with`] besides the surface and the options.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GridInputs {
    /// Trim curves: the grid is generated on the untrimmed surface, filtered by Eqs. (18-19)
    /// against them and relaxed with its new boundary nodes held on them.
    pub trims: Vec<Trim>,
    /// Anchors.
    pub anchors: Vec<Anchor>,
    /// How far from the surface an anchor or a trim point may be, model units. `None` (the
    /// default): twice the surface mesh's mean edge length.
    pub tolerance: Option<f64>,
}

impl GridInputs {
    /// The anchors projected onto the surface.
    ///
    /// # Errors
    /// [`GridError::InvalidInput`] for a non-finite anchor or one farther from the surface
    /// than the tolerance.
    pub(crate) fn validated_anchors(
        &self,
        mesh: &SurfaceMesh,
        surface: &SurfaceIndex,
    ) -> Result<Vec<Anchor>, GridError> {
        let reach = self.reach(mesh);
        self.anchors
            .iter()
            .enumerate()
            .map(|(i, a)| {
                if !a.point.is_finite() {
                    return Err(GridError::InvalidInput(format!(
                        "anchor {i} is not finite ({})",
                        a.point
                    )));
                }
                let sp = surface.closest_point(a.point, None);
                let d = sp.distance_squared.sqrt();
                if d > reach {
                    return Err(GridError::InvalidInput(format!(
                        "anchor {i} at ({:.3}, {:.3}, {:.3}) is {d:.3} from the surface (at most {reach:.3} allowed): \
                         move it onto the surface",
                        a.point.x, a.point.y, a.point.z
                    )));
                }
                Ok(Anchor {
                    point: sp.point,
                    node: a.node,
                })
            })
            .collect()
    }

    fn reach(&self, mesh: &SurfaceMesh) -> f64 {
        self.tolerance.unwrap_or(2.0 * mesh.mean_edge())
    }

    /// The trims checked against the surface and mapped into the parameter plane (a ring's
    /// loops unwrapped point to point).
    ///
    /// # Errors
    /// [`GridError::InvalidInput`] for a loop with fewer than 3 points, a non-finite point, a
    /// point farther from the surface than the tolerance, or loops that cross themselves or
    /// each other in the plane.
    pub(crate) fn plane_trims(
        &self,
        mesh: &SurfaceMesh,
        surface: &SurfaceIndex,
        plane: &Plane,
    ) -> Result<Vec<TrimLoop>, GridError> {
        let reach = self.reach(mesh);
        let mut loops = Vec::with_capacity(self.trims.len());
        for (i, t) in self.trims.iter().enumerate() {
            if t.points.len() < 3 {
                return Err(GridError::InvalidInput(format!(
                    "trim {i} has {} point(s): a closed trim loop needs at least 3",
                    t.points.len()
                )));
            }
            let mut pts: Vec<DVec2> = Vec::with_capacity(t.points.len());
            let mut hint = None;
            for (k, p) in t.points.iter().enumerate() {
                if !p.is_finite() {
                    return Err(GridError::InvalidInput(format!(
                        "point {k} of trim {i} is not finite"
                    )));
                }
                let sp = surface.closest_point(*p, hint);
                hint = Some(sp.triangle);
                let d = sp.distance_squared.sqrt();
                if d > reach {
                    return Err(GridError::InvalidInput(format!(
                        "trim {i} leaves the surface: its point {k} at ({:.3}, {:.3}, {:.3}) is {d:.3} away \
                         (at most {reach:.3} allowed); draw trims on the untrimmed surface",
                        p.x, p.y, p.z
                    )));
                }
                let mut q = plane.at(mesh, sp.triangle, sp.barycentric);
                if let (Some(period), Some(prev)) = (plane.period, pts.last()) {
                    q.x = unwrap_near(q.x, prev.x, period);
                }
                pts.push(q);
            }
            loops.push(TrimLoop {
                points: pts,
                kind: t.kind,
            });
        }
        springgrid_filter::validate_trims(&loops, plane.period)
            .map_err(|e| GridError::InvalidInput(e.to_string()))?;
        Ok(loops)
    }
}
