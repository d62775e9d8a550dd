//! Where `s` saves: a default name from the scenario, the algorithm and the
//! time, in the save directory (the current one unless `--save-dir` says
//! otherwise), never one that exists.

use std::path::{Path, PathBuf};

/// Keeps letters, digits, `.`, `_` and `-`; anything else becomes `-`.
fn clean(s: &str) -> String {
    let out: String = s
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '-'
            }
        })
        .collect();
    out.trim_matches('-').to_string()
}

/// `YYYYmmdd-HHMMSS` in UTC for seconds since the Unix epoch.
pub fn stamp(unix: u64) -> String {
    let days = (unix / 86_400) as i64;
    let secs = unix % 86_400;
    // Civil date from days since 1970-01-01 (H. Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}{m:02}{d:02}-{:02}{:02}{:02}",
        secs / 3600,
        secs / 60 % 60,
        secs % 60
    )
}

/// `dir/scenario-algorithm-stamp.ext`, with `-2`, `-3`, … added when taken.
pub fn default_path(dir: &Path, scenario: &str, algorithm: &str, unix: u64, ext: &str) -> PathBuf {
    let base = format!("{}-{}-{}", clean(scenario), clean(algorithm), stamp(unix));
    let mut path = dir.join(format!("{base}.{ext}"));
    let mut n = 2;
    while path.exists() {
        path = dir.join(format!("{base}-{n}.{ext}"));
        n += 1;
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamps_are_utc_calendar_times() {
        assert_eq!(stamp(0), "19700101-000000");
        assert_eq!(stamp(951_782_400), "20000229-000000");
        assert_eq!(stamp(1_700_000_000), "20231114-221320");
    }

    #[test]
    fn default_names_never_take_an_existing_file() {
        let dir = tempfile::tempdir().unwrap();
        let a = default_path(dir.path(), "my office", "bounded --length 3", 0, "trace");
        assert_eq!(
            a.file_name().unwrap().to_str().unwrap(),
            "my-office-bounded---length-3-19700101-000000.trace"
        );
        std::fs::write(&a, "x").unwrap();
        let b = default_path(dir.path(), "my office", "bounded --length 3", 0, "trace");
        assert_ne!(a, b);
        assert!(b.to_str().unwrap().ends_with("-2.trace"));
    }
}
