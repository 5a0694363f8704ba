//! Target (c): `springgrid::generate_with` on random small surfaces with random options.

use proptest::prelude::*;
use proptest::test_runner::TestRunner;
use springgrid_fuzz::meshes::{MeshSpec, OptionSpec};
use springgrid_fuzz::{Counter, KnownIssues, config, trace};

use crate::regressions::generate_checked;

static RUNS: Counter = Counter::new("pipeline");
static GRIDS: Counter = Counter::new("pipeline Ok (a grid checked)");
static KNOWN: KnownIssues = KnownIssues::new();

#[test]
fn fuzz_generate_with() {
    let mut runner = TestRunner::new(config(1_500));
    let strategy = (MeshSpec::strategy(), OptionSpec::strategy());
    let result = runner.run(&strategy, |(spec, options)| {
        RUNS.tick();
        trace(&(&spec, &options));
        let verdict = generate_checked(&spec, &options).map(|r| {
            if r.is_some() {
                GRIDS.tick();
            }
        });
        KNOWN
            .judge(verdict, &(&spec, &options))
            .map_err(TestCaseError::fail)
    });
    RUNS.report();
    GRIDS.report();
    KNOWN.report("pipeline");
    if let Err(e) = result {
        panic!("{e}");
    }
}
