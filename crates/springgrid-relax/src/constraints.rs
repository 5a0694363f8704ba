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

    /// The constraints of a grid made of some of this one's nodes: `origin[k]` is the node
    /// that new node `k` was. Each new node keeps its node's curve; a point constraint whose
    /// node was dropped goes, the others follow their node's new index. The curves are kept.
    ///
    /// # Panics
    /// If `origin` names a node these constraints do not have.
    pub fn restricted(&self, origin: &[u32]) -> Self {
        let mut new_index = vec![u32::MAX; self.node_curve.len()];
        for (k, &o) in origin.iter().enumerate() {
            new_index[o as usize] = k as u32;
        }
        Self {
            curves: self.curves.clone(),
            node_curve: origin
                .iter()
                .map(|&o| self.node_curve[o as usize])
                .collect(),
            points: self
                .points
                .iter()
                .filter(|p| new_index[p.node as usize] != u32::MAX)
                .map(|p| PointConstraint {
                    node: new_index[p.node as usize],
                    target: p.target,
                })
                .collect(),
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

#[cfg(test)]
mod tests {
    use super::*;
    use springgrid_geometry::{DVec3, Polyline};

    #[test]
    fn restricted_keeps_curves_and_renumbers_points() {
        let c = Constraints {
            curves: vec![Polyline::new(vec![DVec3::ZERO, DVec3::X])],
            node_curve: vec![Some(0), None, Some(0), None],
            points: vec![
                PointConstraint {
                    node: 1,
                    target: DVec3::Y,
                },
                PointConstraint {
                    node: 3,
                    target: DVec3::Z,
                },
            ],
        };
        // New node 0 was node 3, new node 1 was node 2; nodes 0 and 1 are dropped.
        let r = c.restricted(&[3, 2]);
        assert_eq!(r.curves, c.curves);
        assert_eq!(r.node_curve, vec![None, Some(0)]);
        assert_eq!(
            r.points,
            vec![PointConstraint {
                node: 0,
                target: DVec3::Z,
            }]
        );
        r.validate(2).unwrap();
    }
}
