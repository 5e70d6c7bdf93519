//! Input/output for `nureru` runs.
//!
//! * [`vtu`] — ParaView particle frames (VTK XML `UnstructuredGrid`, `.vtu`).
//! * [`pvd`] — the ParaView time-series collection (`.pvd`) that indexes the frames.
//! * [`outdir`] — choosing and preparing a run's output directory without ever
//!   overwriting someone else's files.
//! * [`memory`] — peak resident memory of the process, for run summaries.
//!
//! Every file that a run writes is written atomically: the bytes go to a
//! temporary file in the same directory, which is then renamed over the target
//! (see [`write_atomic`]). A killed run therefore never leaves a half-written
//! frame or collection behind.
//!
//! All fallible functions return [`IoError`], whose messages always name the
//! path involved.

pub mod memory;
pub mod outdir;
mod owned;
pub mod pvd;
pub mod vtu;

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Errors raised by the `io` module. Every variant names the path it concerns.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// An operating-system I/O operation failed.
    #[error("could not {action} '{}': {source}", path.display())]
    Io {
        /// What was being attempted, e.g. "create directory" or "read".
        action: &'static str,
        /// The file or directory concerned.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },

    /// vtkio failed to encode or decode a VTK file.
    #[error("VTK error for '{}': {source}", path.display())]
    Vtk {
        /// The `.vtu` file concerned.
        path: PathBuf,
        /// The underlying vtkio error.
        #[source]
        source: vtkio::Error,
    },

    /// A point-data field does not have one value per point.
    #[error(
        "field '{name}' for '{}' has {actual} values but there are {expected} points",
        path.display()
    )]
    FieldLength {
        /// The `.vtu` file that was to be written.
        path: PathBuf,
        /// The field's name.
        name: String,
        /// The number of points.
        expected: usize,
        /// The number of values the field has.
        actual: usize,
    },

    /// Two point-data fields share a name, or a name is unusable.
    #[error("bad field name '{name}' for '{}': {reason}", path.display())]
    FieldName {
        /// The `.vtu` file that was to be written.
        path: PathBuf,
        /// The offending name.
        name: String,
        /// Why it was rejected (duplicate, empty, ...).
        reason: &'static str,
    },

    /// A file was read but its contents are not what `nureru` expects.
    #[error("invalid data in '{}': {reason}", path.display())]
    InvalidData {
        /// The file concerned.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },

    /// The requested output directory already holds files.
    #[error(
        "output directory '{}' is not empty; pass --force to replace nureru's \
         previous output in it, or choose another --out",
        path.display()
    )]
    OutputDirNotEmpty {
        /// The requested directory.
        path: PathBuf,
    },

    /// An `--out` directory that must never be a run's (root, home, current directory).
    #[error(
        "refusing --out '{}': {reason}; choose a new or dedicated directory",
        path.display()
    )]
    UnsafeOutputDir {
        /// The requested directory.
        path: PathBuf,
        /// Why it is refused.
        reason: &'static str,
    },

    /// A path that must be a directory exists but is something else.
    #[error("'{}' exists and is not a directory", path.display())]
    NotADirectory {
        /// The offending path.
        path: PathBuf,
    },

    /// A run name cannot be used as a directory name.
    #[error("run name '{name}' cannot be used as a directory name under '{}'", base.display())]
    InvalidRunName {
        /// The directory the run directory would have been created in.
        base: PathBuf,
        /// The rejected name.
        name: String,
    },

    /// No unused `name-N` directory was found.
    #[error("no free output directory for run '{name}' under '{}'", base.display())]
    NoFreeOutputDir {
        /// The directory searched.
        base: PathBuf,
        /// The run name.
        name: String,
    },
}

impl IoError {
    /// Shorthand for an [`IoError::Io`] with the given action and path.
    pub(crate) fn io(action: &'static str, path: &Path, source: std::io::Error) -> Self {
        IoError::Io {
            action,
            path: path.to_path_buf(),
            source,
        }
    }
}

/// Environment variable of the full-disk test hook ([`injected_full_disk`]).
pub const FULL_DISK_AFTER_ENV: &str = "NURERU_TEST_DISK_FULL_AFTER";

/// Test hook for the handling of a full disk: with `NURERU_TEST_DISK_FULL_AFTER=N` set,
/// every atomic file write and `series.csv` row after the first N fails with the OS error
/// ENOSPC ("No space left on device"). Unset (always, outside tests), it is `None`.
pub(crate) fn injected_full_disk() -> Option<std::io::Error> {
    static LIMIT: std::sync::OnceLock<Option<u64>> = std::sync::OnceLock::new();
    static WRITES: AtomicU64 = AtomicU64::new(0);
    let limit = (*LIMIT.get_or_init(|| std::env::var(FULL_DISK_AFTER_ENV).ok()?.parse().ok()))?;
    (WRITES.fetch_add(1, Ordering::Relaxed) >= limit).then(|| std::io::Error::from_raw_os_error(28))
}

/// Counter making temporary file names unique within this process.
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Temporary sibling of `path`: same directory, hidden, unique per process and call.
fn temp_sibling(path: &Path) -> Result<PathBuf, IoError> {
    let file_name = path.file_name().ok_or_else(|| IoError::InvalidData {
        path: path.to_path_buf(),
        reason: "path has no file name".to_string(),
    })?;
    let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(file_name);
    tmp_name.push(format!(".{}.{n}.tmp", std::process::id()));
    Ok(path.with_file_name(tmp_name))
}

/// Write a file atomically by streaming into a temporary file in the same
/// directory, flushing it to disk and renaming it over `path`.
///
/// Either the old contents of `path` or the complete new contents are visible
/// at any moment; on error the temporary file is removed and `path` is
/// untouched.
pub(crate) fn write_atomic_with<F>(path: &Path, fill: F) -> Result<(), IoError>
where
    F: FnOnce(&mut BufWriter<File>) -> Result<(), IoError>,
{
    let tmp = temp_sibling(path)?;
    let result = (|| {
        if let Some(e) = injected_full_disk() {
            return Err(IoError::io("write", &tmp, e));
        }
        let file = File::create(&tmp).map_err(|e| IoError::io("create", &tmp, e))?;
        let mut writer = BufWriter::new(file);
        fill(&mut writer)?;
        let file = writer
            .into_inner()
            .map_err(|e| IoError::io("write", &tmp, e.into_error()))?;
        file.sync_all().map_err(|e| IoError::io("sync", &tmp, e))?;
        drop(file);
        std::fs::rename(&tmp, path).map_err(|e| IoError::io("rename temporary file to", path, e))
    })();
    if result.is_err() {
        // Best effort: the temporary file may not even exist.
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Write `bytes` to `path` atomically (temporary file in the same directory,
/// then rename), so readers and crashes never see a partial file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    write_atomic_with(path, |w| {
        w.write_all(bytes)
            .map_err(|e| IoError::io("write", path, e))
    })
}

/// Helpers shared by the unit tests of the `io` submodules.
#[cfg(test)]
pub(crate) mod test_support {
    use std::path::PathBuf;
    use std::sync::atomic::{AtomicU64, Ordering};

    static COUNTER: AtomicU64 = AtomicU64::new(0);

    /// A fresh, empty, unique directory under the system temp dir.
    pub(crate) fn unique_temp_dir(tag: &str) -> PathBuf {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0);
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!(
            "nureru-test-{tag}-{}-{n}-{nanos}",
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).expect("create unique temp dir");
        dir
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn write_atomic_replaces_and_leaves_no_temp_files() {
        let dir = test_support::unique_temp_dir("atomic");
        let target = dir.join("a.txt");
        write_atomic(&target, b"first").unwrap();
        write_atomic(&target, b"second").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"second");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("a.txt")]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn failed_fill_keeps_old_file_and_removes_temp() {
        let dir = test_support::unique_temp_dir("atomic-fail");
        let target = dir.join("b.txt");
        write_atomic(&target, b"old").unwrap();
        let err = write_atomic_with(&target, |_| {
            Err(IoError::InvalidData {
                path: target.clone(),
                reason: "boom".into(),
            })
        })
        .unwrap_err();
        assert!(err.to_string().contains("b.txt"));
        assert_eq!(std::fs::read(&target).unwrap(), b"old");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn io_error_is_send_sync_and_names_path() {
        fn assert_send_sync<T: Send + Sync + 'static>() {}
        assert_send_sync::<IoError>();
        let e = IoError::OutputDirNotEmpty {
            path: PathBuf::from("/x/y"),
        };
        let msg = e.to_string();
        assert!(msg.contains("/x/y") && msg.contains("--force") && msg.contains("--out"));
    }
}
