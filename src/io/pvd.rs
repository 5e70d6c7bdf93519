//! ParaView time-series collections (`.pvd`).
//!
//! A `.pvd` file lists the frames of a run with their simulation times:
//!
//! ```xml
//! <?xml version="1.0"?>
//! <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//!   <Collection>
//!     <DataSet timestep="1e-3" group="" part="0" file="frames/frame_000001.vtu"/>
//!   </Collection>
//! </VTKFile>
//! ```
//!
//! [`PvdWriter`] keeps the list in memory and rewrites the whole file
//! atomically after every change, so the collection on disk is always complete
//! and valid even if the run is killed between frames.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::{IoError, write_atomic};

/// One frame listed in a collection.
#[derive(Debug, Clone, PartialEq)]
pub struct PvdEntry {
    /// Simulation time of the frame, in seconds.
    pub time: f64,
    /// Frame file name relative to the `.pvd` file's directory, e.g. `frames/frame_000001.vtu`.
    pub file: String,
    /// Part index (0 unless a time step is split into several files).
    pub part: u32,
}

/// Writer of a `.pvd` collection that is rewritten atomically on every change.
#[derive(Debug, Clone)]
pub struct PvdWriter {
    /// Location of the `.pvd` file.
    path: PathBuf,
    /// Frames listed so far, in push order.
    entries: Vec<PvdEntry>,
}

impl PvdWriter {
    /// A writer for the collection at `path` with no entries. Nothing is
    /// written until [`write`](Self::write) or [`push`](Self::push) is called.
    pub fn new(path: impl Into<PathBuf>) -> Self {
        PvdWriter {
            path: path.into(),
            entries: Vec::new(),
        }
    }

    /// The path of the `.pvd` file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The frames listed so far, in the order they were pushed.
    pub fn entries(&self) -> &[PvdEntry] {
        &self.entries
    }

    /// Append a frame (`time` in seconds, `file` relative to the `.pvd`
    /// file's directory, `part` index) and rewrite the collection file.
    ///
    /// A non-finite time, or a file name that is empty or absolute, is
    /// rejected with an error and the collection is left unchanged.
    pub fn push(&mut self, time: f64, file: impl Into<String>, part: u32) -> Result<(), IoError> {
        let file = file.into();
        if !time.is_finite() {
            return Err(self.invalid(format!("time {time} of '{file}' is not finite")));
        }
        if file.is_empty() || Path::new(&file).is_absolute() {
            return Err(self.invalid(format!(
                "frame file name '{file}' must be a non-empty relative path"
            )));
        }
        self.entries.push(PvdEntry { time, file, part });
        let result = self.write();
        if result.is_err() {
            // Keep memory and disk in step: the entry was not recorded.
            self.entries.pop();
        }
        result
    }

    /// Rewrite the collection file from the current entries (atomically).
    pub fn write(&self) -> Result<(), IoError> {
        write_atomic(&self.path, self.to_xml().as_bytes())
    }

    /// The collection as XML text, exactly as [`write`](Self::write) stores it.
    pub fn to_xml(&self) -> String {
        let mut s = String::with_capacity(128 + 96 * self.entries.len());
        s.push_str("<?xml version=\"1.0\"?>\n");
        s.push_str("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
        s.push_str("  <Collection>\n");
        for e in &self.entries {
            // `{:e}` prints the shortest digits that parse back to the same
            // f64, so times keep full precision.
            let _ = writeln!(
                s,
                "    <DataSet timestep=\"{:e}\" group=\"\" part=\"{}\" file=\"{}\"/>",
                e.time,
                e.part,
                escape_attr(&e.file)
            );
        }
        s.push_str("  </Collection>\n");
        s.push_str("</VTKFile>\n");
        s
    }

    /// An [`IoError::InvalidData`] about this collection.
    fn invalid(&self, reason: String) -> IoError {
        IoError::InvalidData {
            path: self.path.clone(),
            reason,
        }
    }
}

/// Escape a string for use inside a double-quoted XML attribute; path
/// separators become `/`, which ParaView accepts on every platform.
fn escape_attr(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    for c in raw.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\\' => out.push('/'),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_support::unique_temp_dir;

    /// Minimal attribute extraction for the test: value of `name="..."` in `tag`.
    fn attr<'a>(tag: &'a str, name: &str) -> &'a str {
        let key = format!(" {name}=\"");
        let start = tag.find(&key).unwrap() + key.len();
        let len = tag[start..].find('"').unwrap();
        &tag[start..start + len]
    }

    fn datasets(xml: &str) -> Vec<&str> {
        xml.match_indices("<DataSet ")
            .map(|(i, _)| {
                let end = xml[i..].find("/>").unwrap();
                &xml[i..i + end + 2]
            })
            .collect()
    }

    #[test]
    fn file_lists_every_push_with_exact_times() {
        let dir = unique_temp_dir("pvd");
        let path = dir.join("run.pvd");
        let mut pvd = PvdWriter::new(&path);
        let times: Vec<f64> = (0..25).map(|i| i as f64 * 0.1 + 1.0 / 3.0 * 1e-7).collect();
        for (i, &t) in times.iter().enumerate() {
            pvd.push(t, format!("frames/frame_{i:06}.vtu"), 0).unwrap();
            // After every push the file on disk is complete.
            let xml = std::fs::read_to_string(&path).unwrap();
            assert!(xml.trim_end().ends_with("</VTKFile>"));
            assert_eq!(datasets(&xml).len(), i + 1);
        }

        let xml = std::fs::read_to_string(&path).unwrap();
        assert!(xml.starts_with("<?xml version=\"1.0\"?>"));
        assert!(xml.contains("<VTKFile type=\"Collection\" version=\"0.1\""));
        assert_eq!(xml.matches("<Collection>").count(), 1);
        assert_eq!(xml.matches("</Collection>").count(), 1);
        let sets = datasets(&xml);
        assert_eq!(sets.len(), times.len());
        for (i, (tag, &t)) in sets.iter().zip(&times).enumerate() {
            let parsed: f64 = attr(tag, "timestep").parse().unwrap();
            assert_eq!(parsed.to_bits(), t.to_bits(), "time of entry {i}");
            assert_eq!(attr(tag, "group"), "");
            assert_eq!(attr(tag, "part"), "0");
            assert_eq!(attr(tag, "file"), format!("frames/frame_{i:06}.vtu"));
        }
        assert_eq!(pvd.entries().len(), times.len());
        assert_eq!(xml, pvd.to_xml());
        // No temporary files left behind.
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn empty_collection_and_parts() {
        let dir = unique_temp_dir("pvd-empty");
        let path = dir.join("run.pvd");
        let mut pvd = PvdWriter::new(&path);
        pvd.write().unwrap();
        let xml = std::fs::read_to_string(&path).unwrap();
        assert!(xml.contains("<Collection>") && xml.contains("</Collection>"));
        assert!(datasets(&xml).is_empty());

        pvd.push(0.0, "a&b.vtu", 0).unwrap();
        pvd.push(0.0, "frames\\c.vtu", 1).unwrap();
        let xml = std::fs::read_to_string(&path).unwrap();
        let sets = datasets(&xml);
        assert_eq!(attr(sets[0], "file"), "a&amp;b.vtu");
        assert_eq!(attr(sets[1], "file"), "frames/c.vtu");
        assert_eq!(attr(sets[1], "part"), "1");
        assert_eq!(attr(sets[0], "timestep").parse::<f64>().unwrap(), 0.0);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn bad_entries_are_rejected_without_changing_the_file() {
        let dir = unique_temp_dir("pvd-bad");
        let path = dir.join("run.pvd");
        let mut pvd = PvdWriter::new(&path);
        pvd.push(1.0, "f1.vtu", 0).unwrap();
        let before = std::fs::read_to_string(&path).unwrap();
        assert!(pvd.push(f64::NAN, "f2.vtu", 0).is_err());
        assert!(pvd.push(2.0, "", 0).is_err());
        let err = pvd.push(2.0, "/abs/f.vtu", 0).unwrap_err();
        assert!(err.to_string().contains("run.pvd"));
        assert_eq!(pvd.entries().len(), 1);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn failed_write_does_not_record_entry() {
        let dir = unique_temp_dir("pvd-fail");
        let path = dir.join("missing-subdir").join("run.pvd");
        let mut pvd = PvdWriter::new(&path);
        let err = pvd.push(1.0, "f.vtu", 0).unwrap_err();
        assert!(err.to_string().contains("missing-subdir"));
        assert!(pvd.entries().is_empty());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
