//! Distinct member lengths at a fabrication tolerance: greedy clustering of the sorted lengths.

use serde::{Deserialize, Serialize};

/// One group of members cut to one length.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LengthGroup {
    /// Shortest member of the group, model units.
    pub min: f64,
    /// Longest member of the group, model units; `max − min <= tolerance`.
    pub max: f64,
    /// Number of members in the group.
    pub members: usize,
}

/// The members' lengths grouped at one tolerance.
///
/// "Distinct lengths at tolerance `t`" is the number of groups the greedy rule makes: sort
/// the lengths; the shortest not yet grouped, `l`, opens a group that takes every length
/// `<= l + t`; repeat. Every group spans at most `t`, and no partition into groups of width
/// `<= t` has fewer groups (greedy interval covering is optimal), so the count never grows
/// as `t` grows, and it is 1 for `t >= max − min`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LengthGroups {
    /// The tolerance, model units (the width a group may span).
    pub tolerance: f64,
    /// The groups, shortest first.
    pub groups: Vec<LengthGroup>,
    /// For each member (in the order of the lengths given), its group, an index into
    /// `groups`.
    pub member_group: Vec<u32>,
}

impl LengthGroups {
    /// Groups `lengths` at `tolerance` (see the type's documentation). NaN lengths sort last
    /// and each opens its own group. Cost `O(n log n)`.
    ///
    /// ```
    /// use springgrid_schedule::LengthGroups;
    /// let g = LengthGroups::new(&[1.000, 1.004, 1.0005, 1.010], 0.001);
    /// assert_eq!(g.count(), 3); // {1.000, 1.0005}, {1.004}, {1.010}
    /// assert_eq!(g.member_group, vec![0, 1, 0, 2]);
    /// ```
    pub fn new(lengths: &[f64], tolerance: f64) -> Self {
        let mut order: Vec<u32> = (0..lengths.len() as u32).collect();
        order.sort_by(|&a, &b| lengths[a as usize].total_cmp(&lengths[b as usize]));
        let mut groups: Vec<LengthGroup> = Vec::new();
        let mut member_group = vec![0u32; lengths.len()];
        for &i in &order {
            let l = lengths[i as usize];
            match groups.last_mut() {
                Some(g) if l <= g.min + tolerance => {
                    g.max = l;
                    g.members += 1;
                }
                _ => groups.push(LengthGroup {
                    min: l,
                    max: l,
                    members: 1,
                }),
            }
            member_group[i as usize] = (groups.len() - 1) as u32;
        }
        Self {
            tolerance,
            groups,
            member_group,
        }
    }

    /// The number of distinct lengths: the number of groups.
    pub fn count(&self) -> usize {
        self.groups.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chain_of_close_lengths_is_cut_every_tolerance() {
        // 1.0, 1.0008, 1.0016, 1.0024: each within 1 mm of the previous, but the group
        // opened at 1.0 ends at 1.001.
        let lengths = [1.0, 1.0008, 1.0016, 1.0024];
        let g = LengthGroups::new(&lengths, 0.001);
        assert_eq!(g.count(), 2);
        assert_eq!(g.groups[0].members, 2);
        assert_eq!(g.groups[1].min, 1.0016);
        assert_eq!(g.groups[1].max, 1.0024);
    }

    #[test]
    fn no_members_no_groups() {
        let g = LengthGroups::new(&[], 0.005);
        assert_eq!(g.count(), 0);
    }

    #[test]
    fn zero_tolerance_counts_exactly_equal_lengths() {
        let g = LengthGroups::new(&[2.0, 1.0, 2.0, 3.0], 0.0);
        assert_eq!(g.count(), 3);
        assert_eq!(g.member_group, vec![1, 0, 1, 2]);
    }
}
