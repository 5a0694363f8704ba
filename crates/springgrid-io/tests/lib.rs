//! springgrid-io integration tests, built as one binary.

mod files;
mod garbled;
mod limits;
mod pipeline;
