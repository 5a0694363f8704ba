//! Integration tests on the paper's cases, built as one binary (parry's `tests/lib.rs`).

mod anchors;
mod corners;
mod grading;
mod invariants;
mod many_sided;
mod patch;
mod pipeline_errors;
mod planar;
mod reliability;
mod ring;
mod schedule;
mod stages;
mod surfaces;
mod three_sided;
mod trims;
mod uniform;
mod waist;
