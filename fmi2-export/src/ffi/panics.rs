//! Panics inside an entry point: caught there, logged through the importer's logger, and never
//! printed into the host's stderr.
//!
//! Rust's default panic hook prints "thread ... panicked at ..." (and a backtrace hint) to stderr,
//! which in an FMU is the host application's stderr. The hook installed here (once per loaded
//! library) stays silent for a panic that happens inside one of our entry points and keeps its
//! message and location for the entry point to log; any other panic of the process goes to the hook
//! that was installed before. A `cdylib` links its own copy of the standard library, so in a loaded
//! `.fmu` the hook is that library's and sees only the FMU's own panics; where the layer is linked
//! into a Rust program (tests, benchmarks), the chaining keeps that program's panics as they were.

use std::cell::{Cell, RefCell};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Once;

thread_local! {
    /// Depth of entry points on this thread (an entry point may run inside another's logger).
    static IN_ENTRY: Cell<u32> = const { Cell::new(0) };
    /// The location of the last panic caught on this thread.
    static LOCATION: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Install the hook (the first call only).
fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_ENTRY.with(Cell::get) > 0 {
                let at = info
                    .location()
                    .map(|l| format!("{}:{}:{}", l.file(), l.line(), l.column()));
                LOCATION.with(|s| *s.borrow_mut() = at);
            } else {
                previous(info);
            }
        }));
    });
}

/// The text of a panic payload.
fn payload_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Run `f`, catching a panic silently: `Err` carries "message (at file:line:column)".
pub(super) fn catch<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    install();
    IN_ENTRY.with(|d| d.set(d.get() + 1));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_ENTRY.with(|d| d.set(d.get() - 1));
    r.map_err(|p| {
        let what = payload_text(&*p);
        match LOCATION.with(|s| s.borrow_mut().take()) {
            Some(at) => format!("{what} (at {at})"),
            None => what,
        }
    })
}
