//! Target (c): `springgrid::generate_with` on random small surfaces with random options.

use proptest::prelude::*;
use proptest::test_runner::TestRunner;
use springgrid_fuzz::meshes::{MeshSpec, OptionSpec};
use springgrid_fuzz::{Counter, KnownIssues, config};

use crate::regressions::generate_checked;

static RUNS: Counter = Counter::new("pipeline");
static KNOWN: KnownIssues = KnownIssues::new();

#[test]
fn fuzz_generate_with() {
    let mut runner = TestRunner::new(config(300));
    let strategy = (MeshSpec::strategy(), OptionSpec::strategy());
    let result = runner.run(&strategy, |(spec, options)| {
        RUNS.tick();
        let verdict = generate_checked(&spec, &options).map(|_| ());
        KNOWN
            .judge(verdict, &(&spec, &options))
            .map_err(TestCaseError::fail)
    });
    RUNS.report();
    KNOWN.report("pipeline");
    if let Err(e) = result {
        panic!("{e}");
    }
}
