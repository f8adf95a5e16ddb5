//! The FMUs' own log messages.
//!
//! The `fmi` crate passes every `fmi2CallbackLogger` call of an FMU to the `log` facade, with the
//! instance name as the record's target and `"logger"` as its module path. Without a `log::Log`
//! installed those lines are lost, and with them the FMU's reason for an Error ("parameter delay =
//! 20 s exceeds max_delay = 10 s"). [`install`] sets a small logger that keeps the last FMU lines
//! of the current thread (an FMU calls the logger synchronously, inside the FMI function that the
//! master called on this thread, so parallel simulations in other threads do not mix in), and
//! optionally echoes them to stderr (`--verbose`). The engine appends the lines of the failing
//! instance to its error message ([`take`]).
//!
//! The library does not install the logger by itself (the application owns the `log` facade, and
//! `log::set_logger` succeeds only once): the CLI does; a library user calls [`install`], or
//! installs their own logger and sees the lines there.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Lines kept per thread; older ones are dropped.
const CAPACITY: usize = 32;

/// One log line of an FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuLogLine {
    /// The FMU instance name (the master's instance name).
    pub instance: String,
    /// The `fmi` crate's mapping of the FMI status: OK Info, Warning Warn, Discard Trace,
    /// Error and Fatal Error.
    pub level: log::Level,
    pub message: String,
}

struct FmuLogger {
    /// The most verbose level echoed to stderr, a `log::LevelFilter` as usize (0: none).
    echo: AtomicUsize,
}

static LOGGER: FmuLogger = FmuLogger {
    echo: AtomicUsize::new(0),
};

fn filter_from_usize(n: usize) -> log::LevelFilter {
    log::LevelFilter::iter()
        .nth(n)
        .unwrap_or(log::LevelFilter::Trace)
}

thread_local! {
    static LINES: RefCell<VecDeque<FmuLogLine>> = const { RefCell::new(VecDeque::new()) };
}

/// The `fmi` crate's FMU log records (`fmi-sys` `callback_log`); its own diagnostics are ignored.
fn is_fmu_line(r: &log::Record) -> bool {
    r.module_path() == Some("logger")
}

impl log::Log for FmuLogger {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }

    fn log(&self, r: &log::Record) {
        if !is_fmu_line(r) {
            return;
        }
        let line = FmuLogLine {
            instance: r.target().to_string(),
            level: r.level(),
            message: r.args().to_string(),
        };
        if line.level <= filter_from_usize(self.echo.load(Ordering::Relaxed)) {
            say!(
                "landing-master: FMU log [{}] {}: {}",
                line.instance,
                line.level,
                line.message
            );
        }
        LINES.with(|l| {
            let mut l = l.borrow_mut();
            if l.len() == CAPACITY {
                l.pop_front();
            }
            l.push_back(line);
        });
    }

    fn flush(&self) {}
}

fn is_installed() -> bool {
    std::ptr::addr_eq(
        log::logger() as *const dyn log::Log,
        &LOGGER as *const FmuLogger,
    )
}

/// Install the capturing logger as the process's `log` logger; `echo` also prints every FMU line
/// to stderr. Returns false when another logger is already installed (the lines then go there,
/// and errors carry no FMU lines). Calling it again only changes `echo`.
pub fn install(echo: bool) -> bool {
    install_with_echo(if echo {
        log::LevelFilter::Trace
    } else {
        log::LevelFilter::Off
    })
}

/// [`install`], echoing to stderr the FMU lines at `echo` or more severe (`Off`: none; `Trace`:
/// every line, also those of fmi2Discard).
pub fn install_with_echo(echo: log::LevelFilter) -> bool {
    LOGGER.echo.store(echo as usize, Ordering::Relaxed);
    if log::set_logger(&LOGGER).is_ok() {
        // The FMU lines bypass the level filter (the fmi crate calls the logger directly); this
        // limits the fmi crate's own debug/trace macros, which are ignored anyway.
        log::set_max_level(log::LevelFilter::Warn);
        return true;
    }
    is_installed()
}

/// Forget the lines captured so far on this thread.
pub fn clear() {
    LINES.with(|l| l.borrow_mut().clear());
}

/// Remove and return the lines of `instance` captured on this thread, oldest first.
pub fn take(instance: &str) -> Vec<FmuLogLine> {
    LINES.with(|l| {
        let mut l = l.borrow_mut();
        let (mine, rest): (VecDeque<_>, VecDeque<_>) =
            l.drain(..).partition(|x| x.instance == instance);
        *l = rest;
        mine.into()
    })
}

/// `": the FMU logged: \"a\"; \"b\""` for the lines of `instance`, or "" when there are none.
pub(crate) fn suffix(instance: &str) -> String {
    let lines = take(instance);
    if lines.is_empty() {
        return String::new();
    }
    let quoted: Vec<String> = lines.iter().map(|l| format!("\"{}\"", l.message)).collect();
    format!(": the FMU logged: {}", quoted.join("; "))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fmu_line(instance: &str, message: &str) {
        log::logger().log(
            &log::Record::builder()
                .args(format_args!("{message}"))
                .level(log::Level::Error)
                .module_path(Some("logger"))
                .target(instance)
                .build(),
        );
    }

    #[test]
    fn keeps_the_fmu_lines_per_instance_and_ignores_other_records() {
        assert!(install(false));
        clear();
        fmu_line("a", "first");
        fmu_line("b", "other instance");
        fmu_line("a", "second");
        log::logger().log(
            &log::Record::builder()
                .args(format_args!("fmi crate diagnostics"))
                .level(log::Level::Error)
                .module_path(Some("fmi::fmi2"))
                .target("fmi")
                .build(),
        );
        assert_eq!(suffix("a"), ": the FMU logged: \"first\"; \"second\"");
        assert_eq!(suffix("a"), "");
        let b = take("b");
        assert_eq!(b.len(), 1);
        assert_eq!(b[0].message, "other instance");
        for k in 0..CAPACITY + 5 {
            fmu_line("c", &format!("line {k}"));
        }
        let c = take("c");
        assert_eq!(c.len(), CAPACITY);
        assert_eq!(c[0].message, "line 5");
    }
}
