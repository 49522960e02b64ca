//! What an analysis returns: its report (text, JSON, notes, exit status) or a failure.

use serde_json::Value;

/// An analysis' report: text for a person, one JSON object (`--json`, the Python result's
/// fields), the model's notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    pub text: String,
    pub json: Value,
    pub notes: Vec<String>,
    /// Exit status: 0, or 3 for an unstable operating point reported as data.
    pub status: u8,
}

/// A failure with its exit status (1: invalid input or model error; 3: unstable or diverged;
/// 130: interrupted through the progress callback).
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub message: String,
    pub status: u8,
}

impl<E: std::fmt::Display> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure {
            message: e.to_string(),
            status: 1,
        }
    }
}

/// The exit status of a run stopped by its progress callback (128 + SIGINT, as a shell has it).
pub const INTERRUPTED: u8 = 130;

/// A long run's progress callback: called with the fraction done (monotone, in [0, 1], the last
/// call with 1 when the run completes); returning `false` stops the run between two steps (the
/// run then fails with status [`INTERRUPTED`] and no partial result).
pub type Progress<'a> = &'a mut dyn FnMut(f64) -> bool;
