//! Log capture for the FMU tests: `fmi-sys`'s C logger shim (the host logger of both
//! harnesses) formats the FMU's variadic messages and forwards them to the `log` crate with the
//! instance name as target; they are kept here per test thread and instance. The FMU logs on
//! the thread that calls it, so a test reads its own messages even when another test, running
//! at the same time in the same binary, gives an instance the same name.
#![allow(dead_code)]

use std::collections::HashMap;
use std::sync::{Mutex, MutexGuard, Once};
use std::thread::ThreadId;

/// Messages by (test thread, instance name).
type Messages = HashMap<(ThreadId, String), Vec<String>>;

static LOG: Mutex<Option<Messages>> = Mutex::new(None);

/// The messages (a test that panicked while it held them does not make them unusable).
fn captured() -> MutexGuard<'static, Option<Messages>> {
    LOG.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

struct Capture;
static CAPTURE: Capture = Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        // The shim logs from its module `logger`; other crates' records are not the FMU's.
        if r.module_path() == Some("logger") {
            captured()
                .get_or_insert_with(HashMap::new)
                .entry((std::thread::current().id(), r.target().to_string()))
                .or_default()
                .push(r.args().to_string());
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
    let key = (std::thread::current().id(), name.to_string());
    captured()
        .as_ref()
        .and_then(|m| m.get(&key).cloned())
        .unwrap_or_default()
}
