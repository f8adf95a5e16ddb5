//! One error type for the whole master. Every message names the thing that is wrong (the file and
//! where in it, the instance, the variable, the FMI function and the simulation time).

use std::fmt;

/// What kind of failure an [`Error`] is; the CLI maps [`ErrorKind::Usage`] to exit code 2 and every
/// other kind to exit code 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// Bad command line or bad options (unknown flag, unparsable number).
    Usage,
    /// A file could not be read or written.
    Io,
    /// A file is not well-formed (XML or JSON syntax).
    Syntax,
    /// The system is well-formed but wrong: unknown instance or variable, type mismatch, an input
    /// driven twice, a missing FMU, an unsupported SSP feature.
    System,
    /// An FMU returned Error, Fatal or Discard, or could not be imported or instantiated.
    Fmu,
}

/// An error of the master: a kind and a complete, human-readable message.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    pub kind: ErrorKind,
    pub message: String,
}

impl Error {
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Error {
            kind,
            message: message.into(),
        }
    }
    pub fn usage(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Usage, message)
    }
    pub fn io(what: impl fmt::Display, e: &std::io::Error) -> Self {
        Self::new(ErrorKind::Io, format!("{what}: {e}"))
    }
    pub fn syntax(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Syntax, message)
    }
    pub fn system(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::System, message)
    }
    pub fn fmu(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Fmu, message)
    }
    /// Prefix the message with a context ("in params.ssv: ...").
    pub fn context(mut self, ctx: impl fmt::Display) -> Self {
        self.message = format!("{ctx}: {}", self.message);
        self
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;
