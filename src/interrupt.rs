//! The interruption flag: set by the CLI's Ctrl-C / SIGTERM / SIGHUP handler, read by the
//! long loops of the set-up (geometry, neighbour lists) and by the time loop, which stop
//! cleanly at the next check. A leaf module: every layer may read it.

use std::sync::atomic::{AtomicBool, Ordering};

/// Set when the user asked the process to stop (Ctrl-C or a termination signal).
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// The key of the `(key, message)` error a builder returns when it stopped because of
/// [`INTERRUPTED`] (its caller reports an interruption, not bad input).
pub const KEY: &str = "(interrupted)";

/// Whether an interruption was requested.
pub fn requested() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// `Err((KEY, message))` naming what was being built, when an interruption was requested.
pub fn check(during: &str) -> Result<(), (String, String)> {
    if requested() {
        Err((KEY.to_string(), format!("interrupted while {during}")))
    } else {
        Ok(())
    }
}
