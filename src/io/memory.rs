//! Peak memory use of the running process, for run summaries.
//!
//! On Linux this is the `VmHWM` ("high water mark" of resident set size) line
//! of `/proc/self/status`. Elsewhere no value is available.

/// Peak resident memory of this process in MiB (`VmHWM` in kB / 1024), or
/// `None` where `/proc/self/status` is unavailable or has no `VmHWM` line.
pub fn peak_memory_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    parse_vmhwm_mb(&status)
}

/// Extract `VmHWM` from the text of a `/proc/<pid>/status` file, in MiB.
fn parse_vmhwm_mb(status: &str) -> Option<f64> {
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let mut words = line["VmHWM:".len()..].split_whitespace();
    let value: f64 = words.next()?.parse().ok()?;
    // The kernel always reports kB; refuse anything else rather than guess.
    match words.next() {
        Some("kB") | None => Some(value / 1024.0),
        Some(_) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_status_text() {
        let text = "Name:\tnureru\nVmPeak:\t  999 kB\nVmHWM:\t    2048 kB\nVmRSS:\t 1024 kB\n";
        assert_eq!(parse_vmhwm_mb(text), Some(2.0));
        assert_eq!(parse_vmhwm_mb("Name: x\n"), None);
        assert_eq!(parse_vmhwm_mb("VmHWM: lots kB\n"), None);
        assert_eq!(parse_vmhwm_mb("VmHWM: 5 MB\n"), None);
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn peak_memory_is_positive_on_linux() {
        // Touch some memory so the high-water mark is clearly non-zero.
        let block = vec![1u8; 8 << 20];
        assert_eq!(block.iter().map(|&b| b as usize).sum::<usize>(), 8 << 20);
        let mb = peak_memory_mb().expect("VmHWM available on Linux");
        assert!(mb > 8.0, "peak {mb} MiB should cover the 8 MiB block");
        assert!(mb.is_finite());
    }
}
