//! Writing result files atomically (temp file + rename), refusing to
//! replace existing files unless asked to.

use std::path::{Path, PathBuf};

/// One output file: its name inside the output directory and its bytes.
#[derive(Clone, Debug)]
pub struct Output {
    pub name: String,
    pub bytes: Vec<u8>,
}

/// The outputs of `names` that already exist in `dir`.
pub fn existing(dir: &Path, names: &[String]) -> Vec<PathBuf> {
    names
        .iter()
        .map(|n| dir.join(n))
        .filter(|p| p.exists())
        .collect()
}

/// Checks, before any run, that every output of `names` can be written into
/// `dir`: `dir` is (or is made) a directory that takes files, and each target
/// is absent, or a regular file and `force`.
pub fn check_all(dir: &Path, names: &[String], force: bool) -> Result<(), String> {
    let shown = crate::text::path(dir);
    if dir.symlink_metadata().is_ok() && !dir.is_dir() {
        return Err(format!(
            "{shown}: is not a directory; --out takes a directory"
        ));
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("{shown}: cannot create the directory: {e}"))?;
    for n in names {
        crate::fsio::check_writable(&dir.join(n), force)
            .map_err(|e| format!("{e} (in --out {shown})"))?;
    }
    Ok(())
}

/// Writes the outputs of one experiment into `dir` (created if missing) as a
/// set: each file atomically, and none renamed into place until all are
/// written, so a failure leaves the earlier set whole, never a new CSV beside
/// an old plot. Refuses, before writing anything, if a target exists and
/// `force` is false.
pub fn write_all(
    dir: &Path,
    outputs: &[Output],
    force: bool,
) -> Result<Vec<PathBuf>, crate::fsio::WriteError> {
    let names: Vec<String> = outputs.iter().map(|o| o.name.clone()).collect();
    if !force && let Some(p) = existing(dir, &names).first() {
        return Err(crate::fsio::WriteError {
            unusable: true,
            message: format!(
                "{} exists; add --force to overwrite the results in {}",
                crate::text::path(p),
                crate::text::path(dir)
            ),
        });
    }
    std::fs::create_dir_all(dir).map_err(|e| crate::fsio::WriteError {
        unusable: true,
        message: format!(
            "{}: cannot create the directory: {e}",
            crate::text::path(dir)
        ),
    })?;
    let targets: Vec<PathBuf> = outputs.iter().map(|o| dir.join(&o.name)).collect();
    let files: Vec<(&Path, &[u8])> = targets
        .iter()
        .zip(outputs)
        .map(|(t, o)| (t.as_path(), o.bytes.as_slice()))
        .collect();
    // Existing files were refused above unless `force`: overwrite here.
    crate::fsio::write_set(&files, true, crate::fsio::Durability::EachFile)?;
    Ok(targets)
}
