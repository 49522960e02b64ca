//! How a number is written in a message: plain for ordinary magnitudes, exponent form otherwise.
//! Every layer's messages use it (the parameter files' checks, the FMI layer, the command line),
//! so a range reads the same wherever it is stated.

#![forbid(unsafe_code)]

/// A number as a designer writes it: plain for ordinary magnitudes, exponent form otherwise.
pub fn number(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}
