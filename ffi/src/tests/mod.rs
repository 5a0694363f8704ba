//! Tests of the C ABI called from Rust (the crate has no rlib, so they live in the crate):
//! the boundary, the defaults, and results equal to the Rust API's to the last bit. The C
//! programs under tests/c drive every function from C; `c_dump_matches_rust_api` checks
//! their dump of `sg_generate` against the Rust API.

mod abi;
mod c_dump;
