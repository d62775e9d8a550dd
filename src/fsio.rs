//! Files in and out, at the edges of the process.
//!
//! Writing: a temporary file in the same directory, renamed over the target,
//! so a reader never sees half a file and a crash leaves the old one intact.
//! Existing files are kept unless the caller was told `--force`, and even then
//! only a regular file is replaced: a directory, a device, a FIFO or a socket
//! never is, and a symbolic link is never written through or over (one rule for
//! every command, so that `--force` cannot reach what the user did not name).
//!
//! Reading: bounded as it happens (`Read::take`), so a device that never ends,
//! a pipe or a huge sparse file stops at the limit instead of filling memory,
//! while pipes and `/dev/stdin` still work as streams.

use std::fmt;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// A failed write: `unusable` when the path itself cannot be written (it
/// exists, it is not a regular file, its directory is missing or closed),
/// which is bad input; otherwise the write itself failed (a full disk, EIO).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WriteError {
    pub unusable: bool,
    pub message: String,
}

impl WriteError {
    fn unusable(message: String) -> WriteError {
        WriteError {
            unusable: true,
            message,
        }
    }
}

impl fmt::Display for WriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for WriteError {}

impl From<WriteError> for String {
    fn from(e: WriteError) -> String {
        e.message
    }
}

/// What a non-regular file is, in words.
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else if t.is_symlink() {
        "a symbolic link"
    } else {
        "not a regular file"
    }
}

/// Checks, before any work is done, that `write_atomic(path, _, force)` can
/// succeed: a file name (no trailing `/`), not an existing file without
/// `force`, never anything but a regular file, in a directory that exists and
/// takes new files (tried, not guessed from permission bits). Returns that
/// directory.
pub fn check_writable(path: &Path, force: bool) -> Result<&Path, String> {
    let dir = check_target(path, force)?;
    probe(dir, path)?;
    Ok(dir)
}

/// [`check_writable`] short of trying the directory.
fn check_target(path: &Path, force: bool) -> Result<&Path, String> {
    let shown = crate::text::path(path);
    if path.as_os_str().is_empty() {
        return Err("an empty output path: give a file name".into());
    }
    if path.as_os_str().as_encoded_bytes().ends_with(b"/") {
        return Err(format!(
            "{shown}: ends in `/`, so it names a directory; give a file name"
        ));
    }
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            let to = std::fs::read_link(path)
                .map(|t| crate::text::path(&t))
                .unwrap_or_default();
            let dangling = if path.exists() {
                ""
            } else {
                ", which is missing"
            };
            return Err(format!(
                "{shown}: is a symbolic link (to {to}{dangling}); clew never writes through or over a link, with or without --force: give the path itself"
            ));
        }
        Ok(m) if m.is_dir() => {
            return Err(format!("{shown}: is a directory; give a file name"));
        }
        Ok(m) if !m.is_file() => {
            return Err(format!(
                "{shown}: is {}; clew writes only regular files, and --force replaces only those",
                kind_of(&m)
            ));
        }
        Ok(_) if !force => {
            return Err(format!(
                "{shown}: already exists; pass --force to overwrite it"
            ));
        }
        Ok(_) => {}
        // A file where a directory should be: said plainly below.
        Err(e)
            if matches!(
                e.kind(),
                std::io::ErrorKind::NotFound | std::io::ErrorKind::NotADirectory
            ) => {}
        Err(e) => return Err(format!("{shown}: cannot use this path: {e}")),
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    // One rule for every output, file or directory: missing directories are
    // made when the file is written. Until then the nearest one that exists
    // must be a directory that takes new entries.
    let mut existing = dir;
    while !existing.exists() {
        match existing.parent() {
            Some(p) if !p.as_os_str().is_empty() => existing = p,
            _ => {
                existing = Path::new(".");
                break;
            }
        }
    }
    if !existing.is_dir() {
        return Err(format!(
            "{shown}: {} is not a directory; give a path through directories",
            crate::text::path(existing)
        ));
    }
    Ok(dir)
}

/// The nearest directory at or above `dir` that exists: where a probe can
/// tell whether the missing ones below it can be made.
fn nearest_existing(dir: &Path) -> &Path {
    dir.ancestors()
        .find(|a| !a.as_os_str().is_empty() && a.is_dir())
        .unwrap_or(Path::new("."))
}

/// Whether `dir` takes new files. Permission bits do not tell (root,
/// read-only mounts, ACLs): try.
fn probe(dir: &Path, path: &Path) -> Result<(), String> {
    let dir = nearest_existing(dir);
    let probe = temp_name(dir, path);
    match std::fs::File::create_new(&probe) {
        Ok(_) => {
            let _ = std::fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => Err(format!(
            "{}: cannot create files in {}: {e}",
            crate::text::path(path),
            crate::text::path(dir)
        )),
    }
}

/// `.NAME.PID.K.tmp` beside the target: the process id and a counter keep
/// concurrent writers apart, and the id tells a later run whether the writer
/// is gone (see [`remove_stale`]).
fn temp_name(dir: &Path, target: &Path) -> PathBuf {
    static COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let k = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    dir.join(format!(".{name}.{}.{k}.tmp", std::process::id()))
}

/// Whether process `pid` still runs (so its temporary files are in use).
fn alive(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Ok(pid) = libc::pid_t::try_from(pid) else {
            return false;
        };
        // Signal 0 checks only; EPERM means it exists under another user.
        // SAFETY: kill with signal 0 sends nothing and touches no memory.
        let r = unsafe { libc::kill(pid, 0) };
        r == 0 || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// Removes the temporary files that a killed clew left beside any of
/// `targets` (`.NAME.PID.K.tmp` whose PID no longer runs), so that a write
/// interrupted by kill -9 costs no disk space for long. Returns how many.
pub fn remove_stale(dir: &Path, targets: &[&Path]) -> usize {
    let names: std::collections::HashSet<String> = targets
        .iter()
        .filter_map(|t| t.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .collect();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    let mut removed = 0;
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(file) = file.to_str() else { continue };
        let Some(stale) = stale_of(file) else {
            continue;
        };
        if names.contains(stale.0) && stale.1 != std::process::id() && !alive(stale.1) {
            let is_file = entry.file_type().is_ok_and(|t| t.is_file());
            if is_file && std::fs::remove_file(entry.path()).is_ok() {
                removed += 1;
            }
        }
    }
    removed
}

/// The target name and the writer's pid of a temporary file name.
fn stale_of(file: &str) -> Option<(&str, u32)> {
    let rest = file.strip_prefix('.')?.strip_suffix(".tmp")?;
    let (rest, k) = rest.rsplit_once('.')?;
    let (name, pid) = rest.rsplit_once('.')?;
    if name.is_empty() || !k.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    Some((name, pid.parse().ok()?))
}

/// Whether each file is flushed to the disk before it is renamed in place.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Durability {
    /// One fsync per file: what a single important file gets.
    EachFile,
    /// One sync of the whole filesystem after all files are written: many
    /// small files (an import of 10^5 graphs) in a second, not a minute.
    Once,
}

/// Writes `bytes` to `path` atomically. Refuses an existing `path` unless
/// `force`, and anything but a regular file always. The error is one line
/// naming the path and what to do.
pub fn write_atomic(path: &Path, bytes: &[u8], force: bool) -> Result<(), WriteError> {
    write_set(&[(path, bytes)], force, Durability::EachFile)
}

/// Writes every file of a set, each atomically: all are checked, then all
/// written to temporary files, and only when every one of them is written are
/// they renamed into place. A failure (a full disk) before the renames leaves
/// every target as it was; the renames themselves do not fail short of the
/// directory vanishing.
pub fn write_set(
    files: &[(&Path, &[u8])],
    force: bool,
    durability: Durability,
) -> Result<(), WriteError> {
    let mut dirs = Vec::with_capacity(files.len());
    let mut probed = std::collections::HashSet::new();
    for (path, _) in files {
        let dir = check_target(path, force).map_err(WriteError::unusable)?;
        if probed.insert(dir) {
            probe(dir, path).map_err(WriteError::unusable)?;
        }
        dirs.push(dir);
    }
    let mut temps: Vec<PathBuf> = Vec::with_capacity(files.len());
    let cleanup = |temps: &[PathBuf]| {
        for t in temps {
            let _ = std::fs::remove_file(t);
        }
    };
    for ((path, bytes), dir) in files.iter().zip(&dirs) {
        let tmp = temp_name(dir, path);
        let written = (|| -> std::io::Result<()> {
            std::fs::create_dir_all(dir)?;
            let mut file = std::fs::File::create_new(&tmp)?;
            file.write_all(bytes)?;
            if durability == Durability::EachFile {
                file.sync_all()?;
            }
            Ok(())
        })();
        temps.push(tmp);
        if let Err(e) = written {
            cleanup(&temps);
            return Err(WriteError {
                unusable: false,
                message: format!("{}: cannot write: {e}", crate::text::path(path)),
            });
        }
    }
    if durability == Durability::Once
        && let Some(dir) = dirs.first()
    {
        sync_filesystem(dir).map_err(|e| {
            cleanup(&temps);
            WriteError {
                unusable: false,
                message: format!("{}: cannot sync: {e}", crate::text::path(dir)),
            }
        })?;
    }
    for (i, ((path, _), tmp)) in files.iter().zip(&temps).enumerate() {
        if let Err(e) = place(tmp, path, force) {
            cleanup(&temps[i..]);
            return Err(placing_failed(path, &e));
        }
    }
    let targets: Vec<&Path> = files.iter().map(|(p, _)| *p).collect();
    for dir in probed {
        remove_stale(dir, &targets);
    }
    Ok(())
}

/// [`write_atomic`] for output too large to hold in memory: `write` fills
/// the temporary file, which is then synced and renamed into place as one
/// file of [`write_set`] would be. A failure of `write` leaves the target as
/// it was.
pub fn write_atomic_with(
    path: &Path,
    force: bool,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), WriteError> {
    let dir = check_target(path, force).map_err(WriteError::unusable)?;
    probe(dir, path).map_err(WriteError::unusable)?;
    let tmp = temp_name(dir, path);
    let written = (|| -> std::io::Result<()> {
        std::fs::create_dir_all(dir)?;
        let file = std::fs::File::create_new(&tmp)?;
        let mut out = std::io::BufWriter::new(file);
        write(&mut out)?;
        out.into_inner().map_err(|e| e.into_error())?.sync_all()
    })();
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(WriteError {
            unusable: false,
            message: format!("{}: cannot write: {e}", crate::text::path(path)),
        });
    }
    if let Err(e) = place(&tmp, path, force) {
        let _ = std::fs::remove_file(&tmp);
        return Err(placing_failed(path, &e));
    }
    remove_stale(dir, &[path]);
    Ok(())
}

/// A scratch file beside `target`, named as clew's temporary files are, so
/// that one a killed clew leaves behind is removed by a later write there
/// ([`remove_stale`]). Its directory is made if missing.
pub fn scratch_beside(target: &Path) -> std::io::Result<(PathBuf, std::fs::File)> {
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    std::fs::create_dir_all(dir)?;
    let path = temp_name(dir, target);
    let file = std::fs::File::create_new(&path)?;
    Ok((path, file))
}

/// Why a finished temporary file could not take `path`'s place: a file that
/// appeared there meanwhile is bad input (kept), anything else a failure.
fn placing_failed(path: &Path, e: &std::io::Error) -> WriteError {
    let shown = crate::text::path(path);
    if e.kind() == std::io::ErrorKind::AlreadyExists {
        WriteError::unusable(format!(
            "{shown}: already exists; pass --force to overwrite it"
        ))
    } else {
        WriteError {
            unusable: false,
            message: format!("{shown}: cannot write: {e}"),
        }
    }
}

/// Renames `tmp` to `path`; without `force` never over an existing file.
fn place(tmp: &Path, path: &Path, force: bool) -> std::io::Result<()> {
    if force {
        // What appeared since the check must still be a regular file.
        if let Ok(m) = std::fs::symlink_metadata(path)
            && !m.is_file()
        {
            return Err(std::io::Error::other(format!(
                "it is now {}; left as it is",
                kind_of(&m)
            )));
        }
        return std::fs::rename(tmp, path);
    }
    // A hard link never replaces an existing file, so a file that appeared
    // meanwhile is still kept; filesystems without links fall back to rename.
    match std::fs::hard_link(tmp, path) {
        Ok(()) => std::fs::remove_file(tmp),
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Err(e),
        Err(_) if path.symlink_metadata().is_ok() => Err(std::io::ErrorKind::AlreadyExists.into()),
        Err(_) => std::fs::rename(tmp, path),
    }
}

/// Flushes the filesystem holding `dir` once (Linux `syncfs`; elsewhere,
/// `sync`).
fn sync_filesystem(dir: &Path) -> std::io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use std::os::fd::AsRawFd;
        let d = std::fs::File::open(dir)?;
        // SAFETY: syncfs takes an open descriptor, which `d` holds.
        if unsafe { libc::syncfs(d.as_raw_fd()) } != 0 {
            return Err(std::io::Error::last_os_error());
        }
        Ok(())
    }
    #[cfg(all(unix, not(target_os = "linux")))]
    {
        let _ = dir;
        // SAFETY: sync takes no arguments.
        unsafe { libc::sync() };
        Ok(())
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

/// Reads at most `limit` bytes of `path`, refusing a longer input at the
/// limit (so /dev/zero or a sparse file of terabytes costs `limit`, not all
/// memory) and a directory at once. The error is the reason alone; the caller
/// names the file.
pub fn read_limited(path: &Path, limit: u64) -> Result<Vec<u8>, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("cannot read the file: {e}"))?;
    if file.metadata().is_ok_and(|m| m.is_dir()) {
        return Err("is a directory; give a file".into());
    }
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read the file: {e}"))?;
    if bytes.len() as u64 > limit {
        return Err(format!(
            "the input goes on past {}, the most clew reads here; give a smaller file",
            size(limit)
        ));
    }
    Ok(bytes)
}

/// A byte count in words: "256 MiB", "1000 bytes".
pub fn size(bytes: u64) -> String {
    if bytes >= 1 << 20 && bytes.is_multiple_of(1 << 20) {
        format!("{} MiB", bytes >> 20)
    } else {
        format!("{bytes} bytes")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_refuses_and_forces() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.txt");
        write_atomic(&p, b"one", false).unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"one");
        let err = write_atomic(&p, b"two", false).unwrap_err();
        assert!(err.unusable && err.message.contains("--force"), "{err}");
        assert_eq!(std::fs::read(&p).unwrap(), b"one");
        write_atomic(&p, b"two", true).unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        // No temporary file is left behind.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn missing_directories_are_made_and_a_file_in_the_way_is_a_clear_error() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("no/such/a.txt");
        check_writable(&p, false).unwrap();
        assert!(!dir.path().join("no").exists(), "a check makes nothing");
        write_atomic(&p, b"x", false).unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"x");
        let file = dir.path().join("f");
        std::fs::write(&file, b"").unwrap();
        let err = write_atomic(&file.join("a.txt"), b"x", false).unwrap_err();
        assert!(err.message.contains("is not a directory"), "{err}");
        let err = write_atomic(dir.path(), b"x", true).unwrap_err();
        assert!(err.message.contains("directory"), "{err}");
    }

    #[test]
    fn stale_names_parse() {
        assert_eq!(stale_of(".a.ron.123.0.tmp"), Some(("a.ron", 123)));
        assert_eq!(stale_of(".a.ron.x.0.tmp"), None);
        assert_eq!(stale_of("a.ron"), None);
        assert_eq!(stale_of("..1.0.tmp"), None);
    }
}
