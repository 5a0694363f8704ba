//! springgrid's fuzz targets, on stable Rust (issue 12, "Fuzzing").
//!
//! Each target is a seeded [`proptest`] run: a strategy draws a structured-random input, the
//! target runs it and checks its invariants, and a failure is shrunk to a small input and
//! printed, ready to be kept as a named regression test in `tests/regressions.rs`.
//!
//! - [`corpus`] and [`mutate`]: small valid OBJ, PLY (ASCII, binary little- and big-endian)
//!   and STL (ASCII, binary) files, and byte-level mutations of them, for the mesh readers of
//!   `springgrid-io`. Invariant: no panic; an error's message is not empty; an accepted mesh
//!   has finite positions.
//! - [`meshes`]: tiny surface meshes (a warped square, an annulus, a three-sided patch, the
//!   built-in examples) at random scales from 1e-80 to 1e300, stretched and rotated, with
//!   random grid options, trims and anchors, for `springgrid::generate_with` and the C ABI.
//! - [`abi`]: the calls of the C ABI (`sg_surface_new`, `sg_generate_with`, `sg_filter`)
//!   with those inputs, NULL pointers, counts that overflow or do not match, NaN and
//!   infinite values and unknown enum values. Invariants: never `SG_PANIC`; never a NaN
//!   coordinate with `SG_OK`; on error the out-parameter is untouched and the last error
//!   message says something.
//!
//! Every input stays inside the C contract (no pointer to less memory than its count says)
//! and cheap: meshes of at most a few hundred triangles, counts and iteration limits small,
//! `rho` not below 0.03 (its cost is proportional to `1 / rho`, issue 12 item 3).
//!
//! The bounded run is part of `cargo test -p springgrid-fuzz --release`; the environment
//! variable [`SCALE_VAR`] multiplies every target's count for a long campaign, and
//! [`SEED_VAR`] changes the seed (the default seed is fixed, so the bounded run is
//! reproducible).

#![forbid(unsafe_code)]

pub mod abi;
pub mod corpus;
pub mod meshes;
pub mod mutate;

use std::sync::atomic::{AtomicU64, Ordering};

use proptest::test_runner::{Config, RngSeed};

/// The environment variable multiplying every target's execution count (default 1).
pub const SCALE_VAR: &str = "SPRINGGRID_FUZZ_SCALE";
/// The environment variable holding the seed (a `u64`; default [`DEFAULT_SEED`]).
pub const SEED_VAR: &str = "SPRINGGRID_FUZZ_SEED";
/// The fixed seed of the bounded run.
pub const DEFAULT_SEED: u64 = 0x5eed_0f5e_ed0f_5eed;

/// `cases` times the [`SCALE_VAR`] factor, saturating at `u32::MAX`.
pub fn scaled(cases: u32) -> u32 {
    let scale = std::env::var(SCALE_VAR)
        .ok()
        .and_then(|s| s.trim().parse::<u64>().ok())
        .unwrap_or(1);
    u32::try_from(u64::from(cases).saturating_mul(scale)).unwrap_or(u32::MAX)
}

/// The seed from [`SEED_VAR`], or [`DEFAULT_SEED`].
pub fn seed() -> u64 {
    std::env::var(SEED_VAR)
        .ok()
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or(DEFAULT_SEED)
}

/// A proptest configuration for one target: `cases` (scaled) executions from the seed, no
/// failure files written (finds are kept as named tests instead), and a bounded shrink.
pub fn config(cases: u32) -> Config {
    Config {
        cases: scaled(cases),
        rng_seed: RngSeed::Fixed(seed()),
        failure_persistence: None,
        max_shrink_iters: 4096,
        max_global_rejects: u32::MAX,
        ..Config::default()
    }
}

/// Counts executions of one target (shrinking included) for the report a run prints.
#[derive(Debug)]
pub struct Counter {
    name: &'static str,
    count: AtomicU64,
}

impl Counter {
    /// A counter at zero.
    pub const fn new(name: &'static str) -> Self {
        Self {
            name,
            count: AtomicU64::new(0),
        }
    }
    /// One more execution.
    pub fn tick(&self) {
        self.count.fetch_add(1, Ordering::Relaxed);
    }
    /// One more execution when `yes`.
    pub fn tick_if(&self, yes: bool) {
        if yes {
            self.tick();
        }
    }
    /// Executions so far.
    pub fn get(&self) -> u64 {
        self.count.load(Ordering::Relaxed)
    }
    /// Prints `fuzz <name>: <count> executions` to stderr (shown with `--nocapture`).
    pub fn report(&self) {
        eprintln!("fuzz {}: {} executions", self.name, self.get());
    }
}

/// The environment variable that makes known issues fail the run too (`1`).
pub const STRICT_VAR: &str = "SPRINGGRID_FUZZ_STRICT";

/// Symptoms of issue 12 findings whose fixes belong to other stages this session (the
/// pipeline, relaxation and C ABI owners): `(symptom in the failure message, finding)`.
/// The targets count these and go on, unless [`STRICT_VAR`] is `1`; every other failure
/// fails the run. Remove an entry when its fix lands.
pub const KNOWN_ISSUES: &[(&str, &str)] = &[
    // Empty: the issue-12 findings once listed here (NaN successes near 1e-80, the
    // "min > max" panic) are fixed by the pipeline's working frame and finite checks; a
    // symptom that is not yet fixed goes here with its finding until it is.
];

/// The known issue a failure message shows, if any (never in strict mode).
pub fn known_issue(message: &str) -> Option<&'static str> {
    if std::env::var(STRICT_VAR).is_ok_and(|v| v.trim() == "1") {
        return None;
    }
    KNOWN_ISSUES
        .iter()
        .find(|(symptom, _)| message.contains(symptom))
        .map(|&(_, finding)| finding)
}

/// Counts of known issues met by one target, with the first message of each.
#[derive(Debug, Default)]
pub struct KnownIssues {
    seen: std::sync::Mutex<Vec<(&'static str, u64, String)>>,
}

impl KnownIssues {
    /// An empty tally.
    pub const fn new() -> Self {
        Self {
            seen: std::sync::Mutex::new(Vec::new()),
        }
    }

    /// `Ok` for a pass or a known issue (counted), the message otherwise.
    pub fn judge(
        &self,
        verdict: Result<(), String>,
        input: &dyn std::fmt::Debug,
    ) -> Result<(), String> {
        let Err(message) = verdict else {
            return Ok(());
        };
        let Some(finding) = known_issue(&message) else {
            return Err(message);
        };
        let mut seen = self.seen.lock().unwrap_or_else(|e| e.into_inner());
        match seen.iter_mut().find(|(f, _, _)| *f == finding) {
            Some((_, n, _)) => *n += 1,
            None => seen.push((finding, 1, format!("{message}\n  first input: {input:?}"))),
        }
        Ok(())
    }

    /// Prints each known issue met, its count and its first failure, to stderr.
    pub fn report(&self, target: &str) {
        let seen = self.seen.lock().unwrap_or_else(|e| e.into_inner());
        for (finding, n, first) in seen.iter() {
            eprintln!("fuzz {target}: known issue x{n}: {finding}\n  first: {first}");
        }
    }

    /// Total known-issue hits.
    pub fn total(&self) -> u64 {
        let seen = self.seen.lock().unwrap_or_else(|e| e.into_inner());
        seen.iter().map(|(_, n, _)| n).sum()
    }
}

/// The environment variable naming a file that receives each input before it runs: after a
/// crash that no test harness survives (an abort, the OOM killer), it holds the culprit.
pub const TRACE_VAR: &str = "SPRINGGRID_FUZZ_TRACE";

/// Writes `input` to the [`TRACE_VAR`] file, if set (a no-op otherwise).
pub fn trace(input: &dyn std::fmt::Debug) {
    if let Some(path) = std::env::var_os(TRACE_VAR) {
        let _ = std::fs::write(path, format!("{input:#?}\n"));
    }
}
