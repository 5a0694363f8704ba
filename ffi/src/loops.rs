//! Closed loops handed over as one flat point array with a size per loop and an optional kind
//! per loop: the trims of `sg_generate_with` (3D) and the loops of `sg_filter` (2D).

use springgrid::TrimKind;

use crate::boundary::{Error, Result};
use crate::generate::{SG_TRIM_HOLE, SG_TRIM_OUTLINE};

/// Refuses loop sizes that do not add up to `count` points, before the points are read.
pub(crate) fn check_total(sizes: &[u32], count: usize, count_name: &str) -> Result<()> {
    let total: u64 = sizes.iter().map(|&s| u64::from(s)).sum();
    if total != count as u64 {
        return Err(Error::invalid(format!(
            "the loop sizes add up to {total} points, but {count_name} is {count}"
        )));
    }
    Ok(())
}

/// Splits `points` into loops of `sizes[i]` points each, with `kinds[i]` (missing: a hole).
///
/// # Errors
/// `SG_INVALID_ARGUMENT` when the sizes do not add up to the points (`count_name` is the
/// caller's name for the point count), a loop has fewer than 3 points, or a kind is unknown.
pub(crate) fn split_loops<T: Clone>(
    points: &[T],
    sizes: &[u32],
    kinds: &[u32],
    count_name: &str,
) -> Result<Vec<(Vec<T>, TrimKind)>> {
    check_total(sizes, points.len(), count_name)?;
    let mut loops = Vec::with_capacity(sizes.len());
    let mut start = 0;
    for (i, &n) in sizes.iter().enumerate() {
        if n < 3 {
            return Err(Error::invalid(format!(
                "loop {i} has {n} point(s): a loop needs at least 3"
            )));
        }
        let kind = match kinds.get(i).copied().unwrap_or(SG_TRIM_HOLE) {
            SG_TRIM_HOLE => TrimKind::Hole,
            SG_TRIM_OUTLINE => TrimKind::Outline,
            k => {
                return Err(Error::invalid(format!(
                    "loop {i} has kind {k}, not SG_TRIM_HOLE (0) or SG_TRIM_OUTLINE (1)"
                )));
            }
        };
        loops.push((points[start..start + n as usize].to_vec(), kind));
        start += n as usize;
    }
    Ok(loops)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loops_split_and_errors() {
        let p: Vec<u32> = (0..7).collect();
        let l = split_loops(&p, &[3, 4], &[SG_TRIM_OUTLINE], "n").unwrap();
        assert_eq!(l[0], (vec![0, 1, 2], TrimKind::Outline));
        assert_eq!(l[1], (vec![3, 4, 5, 6], TrimKind::Hole));
        assert!(split_loops(&p, &[3, 3], &[], "n").is_err());
        assert!(split_loops(&p, &[2, 5], &[], "n").is_err());
        assert!(split_loops(&p, &[3, 4], &[9], "n").is_err());
        assert!(check_total(&[3, 4], 7, "n").is_ok());
        assert!(check_total(&[u32::MAX, u32::MAX], 7, "n").is_err());
    }
}
