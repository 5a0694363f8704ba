//! The working frame of the pipeline: the surface scaled by a power of two so that its
//! bounding-box diagonal lies in `[1/√2, √2)`. Every stage then meets coordinates of order
//! one, whether the surface came in millimetres, metres or scaled by 1e-79, and the result is
//! scaled back. A power of two changes only the exponent of each coordinate, so a surface that
//! needs no scaling runs bit for bit as given, and one that does gives the same grid up to the
//! scale.

use std::borrow::Cow;

use springgrid_geometry::{DVec3, Polyline, SurfaceMesh};

use crate::error::GridError;
use crate::inputs::GridInputs;
use crate::options::{GridOptions, GridSize};

/// A uniform scale by a power of two.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Frame {
    /// World length of one working unit.
    scale: f64,
}

impl Frame {
    /// No scaling.
    #[cfg(test)]
    pub const IDENTITY: Self = Self { scale: 1.0 };

    /// The frame of `mesh`.
    ///
    /// # Errors
    /// [`GridError::InvalidInput`] when the surface's extent is zero or not finite (beyond
    /// what `f64` can hold once squared).
    pub fn of(mesh: &SurfaceMesh) -> Result<Self, GridError> {
        let (lo, hi) = mesh.bounds();
        // The largest extent, not the diagonal, so that 1e154-sized boxes do not overflow.
        let extent = (hi - lo).max_element();
        if !(extent.is_finite() && extent > 0.0) {
            return Err(GridError::InvalidInput(format!(
                "the surface's extent is {extent:e}: its coordinates must be finite and not all \
                 equal"
            )));
        }
        let exponent = (extent * std::f64::consts::SQRT_2).log2().round() as i32;
        Ok(Self {
            scale: exp2(exponent),
        })
    }

    /// World units per working unit: a power of two.
    pub fn scale(self) -> f64 {
        self.scale
    }

    /// Whether the frame is the identity.
    pub fn is_identity(self) -> bool {
        self.scale == 1.0
    }

    /// A world point in working units.
    pub fn to_local(self, p: DVec3) -> DVec3 {
        p / self.scale
    }

    /// A working point in world units.
    pub fn to_world(self, p: DVec3) -> DVec3 {
        p * self.scale
    }

    /// A working length in world units.
    pub fn length_to_world(self, l: f64) -> f64 {
        l * self.scale
    }

    /// The mesh in working units.
    ///
    /// # Errors
    /// [`GridError::Surface`] if the scaled mesh fails validation (it cannot where the world
    /// mesh passed, up to underflow of subnormal coordinates).
    pub fn mesh<'a>(self, mesh: &'a SurfaceMesh) -> Result<Cow<'a, SurfaceMesh>, GridError> {
        if self.is_identity() {
            return Ok(Cow::Borrowed(mesh));
        }
        let positions = mesh.positions().iter().map(|&p| self.to_local(p)).collect();
        Ok(Cow::Owned(SurfaceMesh::new(
            positions,
            mesh.triangles().to_vec(),
        )?))
    }

    /// The options in working units (only the edge length has a unit).
    pub fn options(self, options: &GridOptions) -> GridOptions {
        let mut o = *options;
        if let GridSize::EdgeLength(l) = o.size {
            o.size = GridSize::EdgeLength(l / self.scale);
        }
        o
    }

    /// Trims, anchors and the tolerance in working units.
    pub fn inputs(self, inputs: &GridInputs) -> GridInputs {
        let mut i = inputs.clone();
        for t in &mut i.trims {
            t.points.iter_mut().for_each(|p| *p = self.to_local(*p));
        }
        for a in &mut i.anchors {
            a.point = self.to_local(a.point);
        }
        i.tolerance = i.tolerance.map(|t| t / self.scale);
        i
    }

    /// An error whose lengths are in working units, in world units.
    pub fn error_to_world(self, e: GridError) -> GridError {
        match e {
            GridError::TooLarge {
                edge_length,
                n,
                m,
                nodes,
                max_nodes,
            } => GridError::TooLarge {
                edge_length: edge_length.map(|l| self.length_to_world(l)),
                n,
                m,
                nodes,
                max_nodes,
            },
            e => e,
        }
    }

    /// Points back in world units, in place.
    pub fn points_to_world(self, points: &mut [DVec3]) {
        if !self.is_identity() {
            points.iter_mut().for_each(|p| *p = self.to_world(*p));
        }
    }

    /// A polyline back in world units.
    pub fn polyline_to_world(self, line: &Polyline) -> Polyline {
        if self.is_identity() {
            return line.clone();
        }
        Polyline::new(line.points().iter().map(|&p| self.to_world(p)).collect())
    }
}

/// `2^e` for any `e` a finite `f64` extent can need (subnormal powers included).
fn exp2(e: i32) -> f64 {
    // powi is exact for powers of two within range; split the exponent so that neither half
    // leaves the normal range.
    let half = e / 2;
    2f64.powi(half) * 2f64.powi(e - half)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(side: f64) -> SurfaceMesh {
        let p = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(side, 0.0, 0.0),
            DVec3::new(side, side, 0.0),
            DVec3::new(0.0, side, 0.0),
        ];
        SurfaceMesh::new(p, vec![[0, 1, 2], [0, 2, 3]]).unwrap()
    }

    #[test]
    fn the_working_extent_is_of_order_one_at_any_scale() {
        for side in [1e-79, 1e-3, 0.7, 1.0, 60.0, 1e5, 1e150] {
            let mesh = square(side);
            let f = Frame::of(&mesh).unwrap();
            let local = f.mesh(&mesh).unwrap();
            let (lo, hi) = local.bounds();
            let d = (hi - lo).max_element() * std::f64::consts::SQRT_2;
            assert!((0.7..1.42).contains(&d), "side {side}: working extent {d}");
            // Powers of two: the round trip is exact.
            for &p in mesh.positions() {
                assert_eq!(f.to_world(f.to_local(p)), p);
            }
        }
    }

    #[test]
    fn a_unit_surface_is_run_as_given() {
        let mesh = square(0.6);
        let f = Frame::of(&mesh).unwrap();
        assert!(f.is_identity());
        assert!(matches!(f.mesh(&mesh).unwrap(), Cow::Borrowed(_)));
    }

    #[test]
    fn edge_lengths_scale_with_the_frame() {
        let mesh = square(64.0);
        let f = Frame::of(&mesh).unwrap();
        let o = f.options(&GridOptions::DEFAULT.with_size(GridSize::EdgeLength(2.0)));
        let GridSize::EdgeLength(l) = o.size else {
            panic!("size kind changed")
        };
        assert_eq!(f.length_to_world(l), 2.0);
        assert_eq!(l, 2.0 / 128.0);
    }
}
