//! Log capture for the FMU tests: `fmi-sys`'s C logger shim (the host logger of both
//! harnesses) formats the FMU's variadic messages and forwards them to the `log` crate with the
//! instance name as target; they are kept here per test thread and instance. The FMU logs on
//! the thread that calls it, so a test reads its own messages even when another test, running
//! at the same time in the same binary, gives an instance the same name.
#![allow(dead_code)]

use std::sync::{Mutex, Once};
use std::thread::ThreadId;

struct Capture;
static LOG: Mutex<Vec<(ThreadId, String, String)>> = Mutex::new(Vec::new());
static CAPTURE: Capture = Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        // The shim logs from its module `logger`; other crates' records are not the FMU's.
        if r.module_path() == Some("logger") {
            LOG.lock().unwrap().push((
                std::thread::current().id(),
                r.target().to_string(),
                r.args().to_string(),
            ));
        }
    }
    fn flush(&self) {}
}

/// Installs the capture (once per test binary: the binary declares this module once).
pub fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        log::set_logger(&CAPTURE).unwrap();
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged so far, on this thread, by the instance called `name`.
pub fn messages(name: &str) -> Vec<String> {
    let me = std::thread::current().id();
    LOG.lock()
        .unwrap()
        .iter()
        .filter(|(thread, t, _)| *thread == me && t == name)
        .map(|(_, _, m)| m.clone())
        .collect()
}
