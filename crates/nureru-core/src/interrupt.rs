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

/// Items a loop handles before it looks at the flag: a set-up smaller than this is not
/// stopped (it ends in milliseconds, and the time loop stops it at step 0).
pub const CHECK_EVERY: usize = 1 << 16;

/// Whether a loop that has handled `done` items should stop: only past [`CHECK_EVERY`].
pub fn stop_after(done: usize) -> bool {
    done >= CHECK_EVERY && requested()
}

/// `Err((KEY, message))` naming what was being built, when an interruption was requested
/// and the work so far (`done` items) is past [`CHECK_EVERY`].
pub fn check(done: usize, during: &str) -> Result<(), (String, String)> {
    if stop_after(done) {
        Err((KEY.to_string(), format!("interrupted while {during}")))
    } else {
        Ok(())
    }
}
