//! `springgrid`: the command line for batch work.
//!
//! ```text
//! springgrid generate [INPUT] [--example NAME] [--pattern m1|m2|m3|m4] [--n N --m M | --edge-length L]
//!                     [--corners auto|i,j,k,l] [--out DIR]
//! springgrid flatten INPUT --out FLAT.obj
//! springgrid quality GRID.obj [--json]
//! springgrid compare [--example NAME] [--out DIR]
//! ```
#![forbid(unsafe_code)]

mod args;
mod commands;
mod inputs;
mod output;
mod progress;

use clap::Parser;

fn main() -> std::process::ExitCode {
    let cli = args::Cli::parse();
    match commands::run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("springgrid: error: {e}");
            std::process::ExitCode::from(2)
        }
    }
}
