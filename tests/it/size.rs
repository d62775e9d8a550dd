//! Test sizes: a quick default for a developer's rerun, and the full sizes
//! with `CLEW_LARGE=1`, which CI sets (`.ci/run`), so that coverage in CI
//! never falls below what the full sizes give.

/// Whether the full sizes were asked for.
pub fn large() -> bool {
    std::env::var("CLEW_LARGE").is_ok_and(|v| v == "1")
}

/// `quick` cases by default, `full` with `CLEW_LARGE=1`.
pub fn cases(quick: u32, full: u32) -> u32 {
    if large() { full } else { quick }
}
