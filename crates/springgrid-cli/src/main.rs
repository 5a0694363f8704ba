//! `springgrid`: the command line for batch work.
//!
//! ```text
//! springgrid generate [INPUT] [--example NAME] [--pattern m1|m2|m3|m4] [--n N --m M | --edge-length L]
//!                     [--corners auto|i,j,k,l] [--out DIR]
//! springgrid flatten INPUT --out FLAT.obj
//! springgrid quality GRID.obj [--json]
//! springgrid compare [--example NAME] [--out DIR]
//! springgrid example NAME --out SURFACE.obj
//! ```
//!
//! Exit status: 0 done, 2 refused (bad input or options, with the reason on stderr), 3 done
//! with warnings under `--strict-warnings`. Warnings go to stderr as `springgrid: warning:`
//! lines (even with `--quiet`) and into `grid.json`'s `warnings`.
//! ```text
//! ```
#![forbid(unsafe_code)]

mod args;
mod commands;
mod inputs;
mod output;
mod progress;
mod schedule_output;

use clap::Parser;

fn main() -> std::process::ExitCode {
    let cli = args::Cli::parse();
    match commands::run(cli) {
        Ok(commands::Outcome::Done) => std::process::ExitCode::SUCCESS,
        Ok(commands::Outcome::Warned) => std::process::ExitCode::from(commands::WARNING_STATUS),
        Err(e) => {
            use std::io::Write as _;
            let _ = writeln!(std::io::stderr().lock(), "springgrid: error: {e}");
            std::process::ExitCode::from(2)
        }
    }
}
