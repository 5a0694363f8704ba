//! The progress callback as the stages call it: a stage's start, the initial grid's lines.

use crate::error::GridError;
use crate::stage::Stage;

/// Reports the start of `stage`; a `false` from the callback is [`GridError::Cancelled`].
pub(crate) fn go(
    progress: &mut dyn FnMut(Stage, usize, f64) -> bool,
    stage: Stage,
) -> Result<(), GridError> {
    if progress(stage, 0, 0.0) {
        Ok(())
    } else {
        Err(GridError::Cancelled)
    }
}

/// The initial grid's per-line progress as the pipeline reports it: `(Stage::InitialGrid,
/// lines done, fraction done)`.
pub(crate) fn line_progress<'a>(
    progress: &'a mut dyn FnMut(Stage, usize, f64) -> bool,
) -> impl FnMut(usize, usize) -> bool + 'a {
    move |done, total| progress(Stage::InitialGrid, done, done as f64 / total.max(1) as f64)
}
