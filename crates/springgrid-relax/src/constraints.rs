//! Constraint targets (paper section 4.1.3): the surface for every node, a boundary curve for
//! boundary nodes, a point for corners and anchors.

use springgrid_geometry::{DVec3, Polyline};

/// A node held at a point by a point constraint spring (Eq. 11).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointConstraint {
    /// The node.
    pub node: u32,
    /// Where it is held.
    pub target: DVec3,
}

/// Which node is held by what, besides the surface that holds them all.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Constraints {
    /// Curves boundary nodes are held on (Eq. 10).
    pub curves: Vec<Polyline>,
    /// Per node, the curve holding it, or `None` for interior nodes.
    pub node_curve: Vec<Option<u32>>,
    /// Point constraints (Eq. 11).
    pub points: Vec<PointConstraint>,
}

impl Constraints {
    /// No constraint but the surface, for `nodes` nodes.
    pub fn surface_only(nodes: usize) -> Self {
        Self {
            curves: Vec::new(),
            node_curve: vec![None; nodes],
            points: Vec::new(),
        }
    }

    /// Checks the constraints against a grid of `nodes` nodes.
    ///
    /// # Errors
    /// A sentence naming the first inconsistency.
    pub fn validate(&self, nodes: usize) -> Result<(), String> {
        if self.node_curve.len() != nodes {
            return Err(format!(
                "curve assignment for {} nodes, but the grid has {nodes}",
                self.node_curve.len()
            ));
        }
        if let Some((i, c)) = self.node_curve.iter().enumerate().find_map(|(i, c)| {
            c.filter(|&c| c as usize >= self.curves.len())
                .map(|c| (i, c))
        }) {
            return Err(format!(
                "node {i} is held on curve {c}, but there are {} curves",
                self.curves.len()
            ));
        }
        for p in &self.points {
            if p.node as usize >= nodes {
                return Err(format!(
                    "a point constraint names node {} of {nodes}",
                    p.node
                ));
            }
            if !p.target.is_finite() {
                return Err(format!(
                    "the point constraint of node {} is not finite",
                    p.node
                ));
            }
        }
        Ok(())
    }
}
