//! What a command returns: the application's report, or a failure.

pub use crate::app::{Failure, Report as Output};
