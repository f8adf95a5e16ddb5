//! Panics inside an entry point: caught there, logged through the importer's logger, and never
//! printed into the host's stderr.
//!
//! Rust's default panic hook prints "thread ... panicked at ..." (and a backtrace hint) to stderr,
//! which in an FMU is the host application's stderr. The hook installed here (once per loaded
//! library) stays silent for a panic that happens inside one of our entry points and keeps its
//! location for the entry point to log; any other panic of the process goes to the hook that was
//! installed before. A `cdylib` links its own copy of the standard library, so in a loaded `.fmu`
//! the hook is that library's and sees only the FMU's own panics; where the layer is linked into a
//! Rust program (tests, benchmarks), the chaining keeps that program's panics as they were.
//!
//! Nothing here allocates or registers a thread-local destructor: the hook is a plain function
//! (a zero-sized box), the previous hook of a loaded library is the default one (zero-sized too),
//! and the location is kept in a fixed buffer, so that `dlclose` can unmap the library and leaves
//! nothing behind.

use std::cell::Cell;
use std::panic::{AssertUnwindSafe, PanicHookInfo, catch_unwind};
use std::sync::{Once, OnceLock};

type Hook = Box<dyn Fn(&PanicHookInfo<'_>) + Sync + Send + 'static>;

/// The hook that was installed before ours.
static PREVIOUS: OnceLock<Hook> = OnceLock::new();

/// Bytes of a panic location kept ("file:line:column", truncated).
const LOCATION_BYTES: usize = 160;

#[derive(Clone, Copy)]
struct Location {
    text: [u8; LOCATION_BYTES],
    len: usize,
}

thread_local! {
    /// Depth of entry points on this thread (an entry point may run inside another's logger).
    static IN_ENTRY: Cell<u32> = const { Cell::new(0) };
    /// The location of the last panic caught on this thread.
    static LOCATION: Cell<Option<Location>> = const { Cell::new(None) };
}

fn hook(info: &PanicHookInfo<'_>) {
    if IN_ENTRY.with(Cell::get) > 0 {
        let loc = info.location().map(|l| {
            let s = format!("{}:{}:{}", l.file(), l.line(), l.column());
            let mut text = [0u8; LOCATION_BYTES];
            // Truncate at a character boundary.
            let mut len = s.len().min(LOCATION_BYTES);
            while !s.is_char_boundary(len) {
                len -= 1;
            }
            text[..len].copy_from_slice(&s.as_bytes()[..len]);
            Location { text, len }
        });
        LOCATION.with(|c| c.set(loc));
    } else if let Some(previous) = PREVIOUS.get() {
        previous(info);
    }
}

/// Install the hook (the first call only).
fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = PREVIOUS.set(std::panic::take_hook());
        std::panic::set_hook(Box::new(hook));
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
        match LOCATION.with(|c| c.take()) {
            Some(l) => format!("{what} (at {})", String::from_utf8_lossy(&l.text[..l.len])),
            None => what,
        }
    })
}
