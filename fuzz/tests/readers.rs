//! Target (a): the mesh readers of `springgrid-io` on mutated seed files.

use proptest::prelude::*;
use proptest::test_runner::TestRunner;
use springgrid_fuzz::{Counter, config, corpus, mutate};

use crate::regressions::read_everything;

static READS: Counter = Counter::new("readers");

#[test]
fn fuzz_mesh_readers() {
    let seeds = corpus::seeds();
    // Every seed reads as a mesh (else the corpus is not the valid files it claims).
    for s in &seeds {
        springgrid_io::read_surface_from_bytes(&s.bytes, s.format)
            .unwrap_or_else(|e| panic!("seed {}: {e}", s.name));
    }
    let mut runner = TestRunner::new(config(100_000));
    let strategy = (0..seeds.len(), mutate::mutations(6));
    let result = runner.run(&strategy, |(seed, mutations)| {
        READS.tick();
        let bytes = mutate::apply(&seeds[seed].bytes, &mutations);
        read_everything(&bytes)
            .map_err(|e| TestCaseError::fail(format!("{}: {e}", seeds[seed].name)))
    });
    READS.report();
    if let Err(e) = result {
        panic!("{e}");
    }
}
