//! The fuzz targets (a bounded, seeded run of each) and the regression tests kept from what
//! they found. One binary: `cargo test -p springgrid-fuzz --release`.
//! `SPRINGGRID_FUZZ_SCALE=N` runs every target N times longer; add `-- --nocapture` to see
//! the execution counts.

mod abi;
mod pipeline;
mod readers;
mod regressions;
