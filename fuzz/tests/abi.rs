//! Target (b): `sg_surface_new`, `sg_generate_with` and `sg_filter` of the C ABI.

use proptest::prelude::*;
use proptest::test_runner::TestRunner;
use springgrid_fuzz::abi::{FilterCase, GenerateCase, SG_OK};
use springgrid_fuzz::{Counter, KnownIssues, config, trace};

static GENERATE: Counter = Counter::new("abi sg_surface_new + sg_generate_with");
static GENERATE_OK: Counter = Counter::new("abi sg_generate_with SG_OK (a result checked)");
static GENERATE_KNOWN: KnownIssues = KnownIssues::new();
static FILTER: Counter = Counter::new("abi sg_filter");
static FILTER_OK: Counter = Counter::new("abi sg_filter SG_OK (a result checked)");
static FILTER_KNOWN: KnownIssues = KnownIssues::new();

#[test]
fn fuzz_sg_surface_new_and_sg_generate_with() {
    let mut runner = TestRunner::new(config(1_500));
    let result = runner.run(&GenerateCase::strategy(), |case| {
        GENERATE.tick();
        trace(&case);
        GENERATE_KNOWN
            .judge(case.run().map(|s| GENERATE_OK.tick_if(s == SG_OK)), &case)
            .map_err(TestCaseError::fail)
    });
    GENERATE.report();
    GENERATE_OK.report();
    GENERATE_KNOWN.report("abi sg_generate_with");
    if let Err(e) = result {
        panic!("{e}");
    }
}

#[test]
fn fuzz_sg_filter() {
    let mut runner = TestRunner::new(config(15_000));
    let result = runner.run(&FilterCase::strategy(), |case| {
        FILTER.tick();
        trace(&case);
        FILTER_KNOWN
            .judge(case.run().map(|s| FILTER_OK.tick_if(s == SG_OK)), &case)
            .map_err(TestCaseError::fail)
    });
    FILTER.report();
    FILTER_OK.report();
    FILTER_KNOWN.report("abi sg_filter");
    if let Err(e) = result {
        panic!("{e}");
    }
}
