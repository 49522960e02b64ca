//! Log capture for the FMU tests: `fmi-sys`'s C logger shim (the host logger of both
//! harnesses) formats the FMU's variadic messages and forwards them to the `log` crate with the
//! instance name as target; they are kept here per instance.
#![allow(dead_code)]

use std::sync::{Mutex, Once};

struct Capture;
static LOG: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());
static CAPTURE: Capture = Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        // The shim logs from its module `logger`; other crates' records are not the FMU's.
        if r.module_path() == Some("logger") {
            LOG.lock()
                .unwrap()
                .push((r.target().to_string(), r.args().to_string()));
        }
    }
    fn flush(&self) {}
}

/// Installs the capture (once per test binary).
pub fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        log::set_logger(&CAPTURE).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged so far by the instance called `name`.
pub fn messages(name: &str) -> Vec<String> {
    LOG.lock()
        .unwrap()
        .iter()
        .filter(|(t, _)| t == name)
        .map(|(_, m)| m.clone())
        .collect()
}
