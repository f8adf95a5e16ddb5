//! Logging of an instance: the records, where they go, and which categories are on (FMI 2.0
//! section 2.1.5, fmi2CallbackLogger and fmi2SetDebugLogging).

use super::{Instance, LogCategory, Status};
use crate::model::Model;
use crate::state_machine::Function;

/// One log message as it was (or would have been) passed to the importer's logger.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    pub status: Status,
    pub category: LogCategory,
    pub message: String,
}

/// Where log messages go: kept in memory (in-process use and tests) or passed to a callback (the C ABI).
pub enum Sink {
    Memory(Vec<LogRecord>),
    Callback(LogCallback),
}

/// A logger callback: status, category, message.
pub type LogCallback = Box<dyn FnMut(Status, LogCategory, &str) + Send>;

/// Decimal numbers longer than this many characters are rewritten by [`shorten_numbers`].
const LONG_NUMBER: usize = 24;

/// `message` with every decimal number written out in more than 24 characters (Rust's `Display`
/// of 1e300 has 301 digits, of 1e-300 302) replaced by its shortest round-trip form with an
/// exponent (`1e300`): the messages of the layer and of every model are formatted with `{}`, and
/// a user's absurd value must not turn one log line into a screenful of digits.
pub fn shorten_numbers(message: &str) -> std::borrow::Cow<'_, str> {
    let b = message.as_bytes();
    let is_num = |c: u8| c.is_ascii_digit() || c == b'.';
    let mut out = String::new();
    let mut last = 0;
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && (i == 0 || !is_num(b[i - 1])) {
            let start = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < b.len() && is_num(b[j]) {
                j += 1;
            }
            if j - start > LONG_NUMBER
                && let Ok(x) = message[start..j].parse::<f64>()
            {
                out.push_str(&message[last..start]);
                out.push_str(&format!("{x:?}"));
                last = j;
            }
            i = j;
        } else {
            i += 1;
        }
    }
    if last == 0 {
        return std::borrow::Cow::Borrowed(message);
    }
    out.push_str(&message[last..]);
    std::borrow::Cow::Owned(out)
}

/// Most records kept by a memory sink; older ones are dropped so that a long run cannot exhaust memory.
const MEMORY_SINK_LIMIT: usize = 10_000;

impl<M: Model> Instance<M> {
    /// Messages of a memory sink (empty for a callback sink).
    pub fn logs(&self) -> Vec<LogRecord> {
        match &self.sink {
            Sink::Memory(v) => v.clone(),
            Sink::Callback(_) => Vec::new(),
        }
    }

    /// Log `message` under `category` if that category is enabled.
    pub fn log(&mut self, status: Status, category: LogCategory, message: &str) {
        let all = self.log_enabled[LogCategory::All as usize];
        if !(self.log_enabled[category as usize] || all && status == Status::Ok) {
            return;
        }
        let message = &*shorten_numbers(message);
        match &mut self.sink {
            Sink::Memory(v) => {
                if v.len() >= MEMORY_SINK_LIMIT {
                    v.remove(0);
                }
                v.push(LogRecord {
                    status,
                    category,
                    message: message.to_string(),
                });
            }
            Sink::Callback(f) => f(status, category, message),
        }
    }

    /// Log a non-OK status under its status category and return it.
    pub fn fail(&mut self, status: Status, message: &str) -> Status {
        self.log(status, LogCategory::for_status(status), message);
        status
    }

    // ---------------------------------------------------------------- logging control

    /// `fmi2SetDebugLogging`: with no categories, switch the debug categories (`logEvents`, `logAll`);
    /// with categories, switch exactly those. Unknown category names are refused.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if let Err(s) = self.require(Function::SetDebugLogging) {
            return s;
        }
        if categories.is_empty() {
            for c in LogCategory::DEBUG {
                self.log_enabled[c as usize] = on;
            }
            return Status::Ok;
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match LogCategory::from_name(c) {
                Some(cat) => idx.push(cat as usize),
                None => {
                    let msg = format!(
                        "fmi2SetDebugLogging: unknown log category \"{c}\"; declared: {}",
                        LogCategory::EVERY
                            .iter()
                            .map(|c| c.name())
                            .collect::<Vec<_>>()
                            .join(", ")
                    );
                    return self.fail(Status::Error, &msg);
                }
            }
        }
        for i in idx {
            self.log_enabled[i] = on;
        }
        Status::Ok
    }
}

#[cfg(test)]
mod tests {
    use super::shorten_numbers;

    #[test]
    fn long_numbers_are_shortened_and_others_kept() {
        let big = format!("parameter delay = {} s exceeds max_delay = 10 s", 1e300);
        assert_eq!(
            shorten_numbers(&big),
            "parameter delay = 1e300 s exceeds max_delay = 10 s"
        );
        let small = format!("dt = {} s, t = {}", -1e-300, 0.1 + 0.2);
        assert_eq!(
            shorten_numbers(&small),
            "dt = -1e-300 s, t = 0.30000000000000004"
        );
        let plain = "GUID {1dd37b8e-a755-8253-91df-0fdc38f884fe} at t = 20.737 s, n = 12345678";
        assert_eq!(shorten_numbers(plain), plain);
    }
}
