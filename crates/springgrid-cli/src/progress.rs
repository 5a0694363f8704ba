//! Progress on stderr for long runs.

use std::io::Write;
use std::time::Instant;

use springgrid::Stage;

/// Prints each stage as it starts and the relaxation every 50 steps.
#[derive(Debug)]
pub struct Progress {
    quiet: bool,
    start: Instant,
}

impl Progress {
    pub fn new(quiet: bool) -> Self {
        Self {
            quiet,
            start: Instant::now(),
        }
    }

    pub fn report(&mut self, stage: Stage, iteration: usize, residual: f64) -> bool {
        if self.quiet {
            return true;
        }
        let t = self.start.elapsed().as_secs_f64();
        let mut err = std::io::stderr().lock();
        if iteration == 0 {
            let _ = writeln!(err, "[{t:6.2}s] {}", stage.name());
        } else if stage == Stage::InitialGrid {
            // The third argument is the fraction of lines placed.
            if iteration % 500 == 0 {
                let _ = writeln!(err, "[{t:6.2}s]   initial grid {:.0}%", 100.0 * residual);
            }
        } else if iteration % 50 == 0 {
            let _ = writeln!(
                err,
                "[{t:6.2}s]   {} step {iteration}, largest move {residual:.1e} of an edge",
                stage.name()
            );
        }
        true
    }
}
