//! Seeded random call sequences over the exported FMI functions (in-process), with valid and
//! hostile arguments: NULL arrays, unknown value references, NaN and huge values, garbage FMU
//! state pointers, corrupted serialized states, steps that are too long, calls in the wrong state.
//!
//! The oracle after every call: no fmi2Fatal (a panic) and no fmi2Pending; no call slower than a
//! watchdog bound; a refused set changes no value; whenever the outputs can be read, every one is
//! finite. The suite runs a fixed seed set; `EDGT_FUZZ_SEEDS=N EDGT_FUZZ_CALLS=M cargo test
//! --release --test fmu fmu_fuzz::` runs longer (seeds 1..=N, M calls each).

use crate::inprocess;

use edgt::fmi2::core::variable::VarType;
use edgt::fmi2::exports::*;
use edgt::fmi2::gearbox::variables::table;
use edgt::fmi2::types::*;
use edgt::model::Gearbox;
use inprocess::*;
use std::ffi::CString;
use std::time::{Duration, Instant};

/// xorshift64*: small, seeded, reproducible.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len() as u64) as usize]
    }
}

/// No single call may take longer (the work per fmi2DoStep is capped by max_internal_steps).
const WATCHDOG: Duration = Duration::from_secs(30);

struct Fuzz {
    rng: Rng,
    c: Component,
    name: String,
    reals: Vec<u32>,
    integers: Vec<u32>,
    real_outputs: Vec<u32>,
    states: Vec<fmi2FMUstate>,
    time: f64,
}

impl Fuzz {
    fn value(&mut self) -> f64 {
        let r = &mut self.rng;
        match r.below(10) {
            0 => f64::NAN,
            1 => r.pick(&[f64::INFINITY, f64::NEG_INFINITY, 1e308, -1e308, 5e-324]),
            2 => 0.0,
            3 => -(r.below(5000) as f64),
            _ => r.below(5000) as f64 / r.pick(&[1.0, 10.0, 1000.0, 1e6]),
        }
    }

    fn vr(&mut self, pool_is_integer: bool) -> u32 {
        if self.rng.chance(10) {
            return self.rng.pick(&[9_999, u32::MAX, 137, 500]);
        }
        let pool = if pool_is_integer {
            &self.integers
        } else {
            &self.reals
        };
        pool[self.rng.below(pool.len() as u64) as usize]
    }

    /// All real variables, or None if they cannot be read now.
    fn read_reals(&self) -> Option<Vec<f64>> {
        let mut v = vec![0.0; self.reals.len()];
        let s = unsafe {
            fmi2GetReal(
                self.c.0,
                self.reals.as_ptr(),
                self.reals.len(),
                v.as_mut_ptr(),
            )
        };
        (s == fmi2Status::fmi2OK).then_some(v)
    }

    fn check_outputs_finite(&self, context: &str) {
        let mut v = vec![0.0; self.real_outputs.len()];
        let s = unsafe {
            fmi2GetReal(
                self.c.0,
                self.real_outputs.as_ptr(),
                self.real_outputs.len(),
                v.as_mut_ptr(),
            )
        };
        if s == fmi2Status::fmi2OK {
            for (x, vr) in v.iter().zip(&self.real_outputs) {
                assert!(
                    x.is_finite(),
                    "{}: output vr {vr} = {x} after {context}",
                    self.name
                );
            }
        }
    }

    fn call(&mut self) -> (String, fmi2Status) {
        let c = self.c.0;
        // Mostly the way forward through the life cycle, so that steps are taken; every other
        // call anywhere.
        let op = if self.rng.chance(60) {
            self.rng
                .pick(&[1, 2, 1, 2, 18, 18, 18, 18, 18, 18, 8, 11, 12])
        } else {
            self.rng.below(22)
        };
        unsafe {
            match op {
                0 => {
                    let start = self.rng.pick(&[0.0, 0.0, f64::NAN, -1.0]);
                    let stop_defined = self.rng.pick(&[FMI2_FALSE, FMI2_TRUE]);
                    let stop = self.rng.pick(&[0.05, 1.0, -1.0, f64::NAN]);
                    let s = fmi2SetupExperiment(c, FMI2_FALSE, 0.0, start, stop_defined, stop);
                    if s == fmi2Status::fmi2OK && start.is_finite() {
                        self.time = start;
                    }
                    ("SetupExperiment".into(), s)
                }
                1 => (
                    "EnterInitializationMode".into(),
                    fmi2EnterInitializationMode(c),
                ),
                2 => (
                    "ExitInitializationMode".into(),
                    fmi2ExitInitializationMode(c),
                ),
                3 => ("Terminate".into(), fmi2Terminate(c)),
                4 => {
                    let s = fmi2Reset(c);
                    if s == fmi2Status::fmi2OK {
                        self.time = 0.0;
                    }
                    ("Reset".into(), s)
                }
                5 | 6 => {
                    let integer = op == 6;
                    let n = self.rng.below(4) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| self.vr(integer)).collect();
                    let null = self.rng.chance(10) && n > 0;
                    let vp = if null { std::ptr::null() } else { vrs.as_ptr() };
                    let s = if integer {
                        let mut out = vec![0; n];
                        fmi2GetInteger(c, vp, n, out.as_mut_ptr())
                    } else {
                        let mut out = vec![0.0; n];
                        fmi2GetReal(c, vp, n, out.as_mut_ptr())
                    };
                    ("Get".into(), s)
                }
                7 => {
                    let vr = [self.vr(false)];
                    let mut b = [0];
                    let mut st = [std::ptr::null()];
                    let n = self.rng.below(2) as usize;
                    let s = if self.rng.chance(50) {
                        fmi2GetBoolean(c, vr.as_ptr(), n, b.as_mut_ptr())
                    } else {
                        fmi2GetString(c, vr.as_ptr(), n, st.as_mut_ptr())
                    };
                    ("GetBoolean/String".into(), s)
                }
                8 | 9 => {
                    let integer = op == 9;
                    let n = 1 + self.rng.below(3) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| self.vr(integer)).collect();
                    let before = self.read_reals();
                    let s = if integer {
                        let vals: Vec<i32> = (0..n)
                            .map(|_| self.rng.pick(&[0, 1, 2, -1, 16, 100_000_000, i32::MAX]))
                            .collect();
                        fmi2SetInteger(c, vrs.as_ptr(), n, vals.as_ptr())
                    } else {
                        let vals: Vec<f64> = (0..n).map(|_| self.value()).collect();
                        fmi2SetReal(c, vrs.as_ptr(), n, vals.as_ptr())
                    };
                    // A refused set changes nothing.
                    if s == fmi2Status::fmi2Error
                        && let (Some(a), Some(b)) = (before, self.read_reals())
                    {
                        let same = a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits());
                        assert!(same, "{}: a refused set changed values", self.name);
                    }
                    ("Set".into(), s)
                }
                10 => {
                    let vr = [self.vr(false)];
                    let b = [FMI2_TRUE];
                    let text = CString::new("x").unwrap();
                    let st = [text.as_ptr()];
                    let s = if self.rng.chance(50) {
                        fmi2SetBoolean(c, vr.as_ptr(), 1, b.as_ptr())
                    } else {
                        fmi2SetString(c, vr.as_ptr(), 1, st.as_ptr())
                    };
                    ("SetBoolean/String".into(), s)
                }
                11 => {
                    let mut slot = if !self.states.is_empty() && self.rng.chance(30) {
                        self.states[self.rng.below(self.states.len() as u64) as usize]
                    } else {
                        std::ptr::null_mut()
                    };
                    let fresh = slot.is_null();
                    let s = fmi2GetFMUstate(c, &mut slot);
                    if s == fmi2Status::fmi2OK && fresh {
                        self.states.push(slot);
                    }
                    ("GetFMUstate".into(), s)
                }
                12 => {
                    // A live state, NULL or a pointer the instance never handed out.
                    let ptr = match self.rng.below(4) {
                        0 => std::ptr::null_mut(),
                        1 => 0x1234_5678 as fmi2FMUstate,
                        _ if !self.states.is_empty() => {
                            self.states[self.rng.below(self.states.len() as u64) as usize]
                        }
                        _ => 0x10 as fmi2FMUstate,
                    };
                    let s = fmi2SetFMUstate(c, ptr);
                    if s == fmi2Status::fmi2OK {
                        let mut t = 0.0;
                        if fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
                            == fmi2Status::fmi2OK
                        {
                            self.time = t;
                        }
                    }
                    ("SetFMUstate".into(), s)
                }
                13 => {
                    let s = if !self.states.is_empty() && self.rng.chance(70) {
                        let i = self.rng.below(self.states.len() as u64) as usize;
                        let mut slot = self.states[i];
                        let s = fmi2FreeFMUstate(c, &mut slot);
                        if s == fmi2Status::fmi2OK {
                            self.states.swap_remove(i);
                        }
                        s
                    } else {
                        let mut garbage = 0x4321 as fmi2FMUstate;
                        fmi2FreeFMUstate(c, &mut garbage)
                    };
                    ("FreeFMUstate".into(), s)
                }
                14 => {
                    if self.states.is_empty() {
                        return ("Serialize (no state)".into(), fmi2Status::fmi2OK);
                    }
                    let st = self.states[self.rng.below(self.states.len() as u64) as usize];
                    let mut size = 0usize;
                    let s = fmi2SerializedFMUstateSize(c, st, &mut size);
                    if s != fmi2Status::fmi2OK {
                        return ("SerializedFMUstateSize".into(), s);
                    }
                    let mut bytes = vec![0 as fmi2Byte; size];
                    let s = fmi2SerializeFMUstate(c, st, bytes.as_mut_ptr(), size);
                    if s != fmi2Status::fmi2OK {
                        return ("SerializeFMUstate".into(), s);
                    }
                    if self.rng.chance(50) {
                        let i = self.rng.below(size as u64) as usize;
                        bytes[i] ^= 0x5a;
                    }
                    let mut slot = std::ptr::null_mut();
                    let s = fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut slot);
                    if s == fmi2Status::fmi2OK {
                        self.states.push(slot);
                    }
                    ("DeSerializeFMUstate".into(), s)
                }
                15 => (
                    "GetDirectionalDerivative".into(),
                    fmi2GetDirectionalDerivative(
                        c,
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        std::ptr::null_mut(),
                    ),
                ),
                16 => {
                    let vr = [self.vr(false)];
                    let order = [self.rng.pick(&[1, 1, 0, 2, -1])];
                    let value = [self.value() * 1e3];
                    (
                        "SetRealInputDerivatives".into(),
                        fmi2SetRealInputDerivatives(
                            c,
                            vr.as_ptr(),
                            1,
                            order.as_ptr(),
                            value.as_ptr(),
                        ),
                    )
                }
                17 => {
                    let vr = [self.vr(false)];
                    let order = [1];
                    let mut value = [0.0];
                    (
                        "GetRealOutputDerivatives".into(),
                        fmi2GetRealOutputDerivatives(
                            c,
                            vr.as_ptr(),
                            1,
                            order.as_ptr(),
                            value.as_mut_ptr(),
                        ),
                    )
                }
                18 => {
                    let h = self
                        .rng
                        .pick(&[1e-4, 1e-3, 1e-3, 5e-3, 0.0, -1e-3, f64::NAN, 1e3]);
                    let t = if self.rng.chance(85) {
                        self.time
                    } else {
                        self.rng
                            .pick(&[self.time + 1.0, -5.0, f64::NAN, self.time + 1e-15])
                    };
                    let s = fmi2DoStep(c, t, h, FMI2_TRUE);
                    let mut last = 0.0;
                    if fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut last)
                        == fmi2Status::fmi2OK
                    {
                        self.time = last;
                    }
                    (format!("DoStep(t = {t}, h = {h})"), s)
                }
                19 => ("CancelStep".into(), fmi2CancelStep(c)),
                20 => {
                    let kind = self.rng.pick(&[0, 1, 2, 3, 7, -1]);
                    let mut st = fmi2Status::fmi2OK;
                    let mut r = 0.0;
                    let mut i = 0;
                    let mut b = 0;
                    let mut text = std::ptr::null();
                    let s = match self.rng.below(5) {
                        0 => fmi2GetStatus(c, kind, &mut st),
                        1 => fmi2GetRealStatus(c, kind, &mut r),
                        2 => fmi2GetIntegerStatus(c, kind, &mut i),
                        3 => fmi2GetBooleanStatus(c, kind, &mut b),
                        _ => fmi2GetStringStatus(c, kind, &mut text),
                    };
                    ("Get*Status".into(), s)
                }
                _ => {
                    let names = [c"logCalls", c"logStatusWarning", c"nonsense"];
                    let cat = [self.rng.pick(&names).as_ptr()];
                    let n = self.rng.below(2) as usize;
                    let on = self.rng.pick(&[FMI2_TRUE, FMI2_FALSE]);
                    (
                        "SetDebugLogging".into(),
                        fmi2SetDebugLogging(c, on, n, cat.as_ptr()),
                    )
                }
            }
        }
    }
}

fn fuzz(seed: u64, calls: usize) -> usize {
    let gb = Gearbox::reference();
    let t = table(&gb).unwrap();
    let of = |ty: VarType| -> Vec<u32> {
        t.variables
            .iter()
            .filter(|v| v.var_type == ty)
            .map(|v| v.value_reference)
            .collect()
    };
    let real_outputs = t
        .variables
        .iter()
        .filter(|v| v.is_output() && v.var_type == VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let name = format!("fuzz-{seed}");
    let mut f = Fuzz {
        rng: Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1),
        c: instantiate(&name),
        name: name.clone(),
        reals: of(VarType::Real),
        integers: of(VarType::Integer),
        real_outputs,
        states: Vec::new(),
        time: 0.0,
    };
    let mut steps = 0;
    for k in 0..calls {
        let started = Instant::now();
        let (what, status) = f.call();
        if what.starts_with("DoStep") && status == fmi2Status::fmi2OK {
            steps += 1;
        }
        if std::env::var("EDGT_FUZZ_TRACE").is_ok() {
            eprintln!("{k}: {what} -> {status:?} {:?}", messages(&name).last());
        }
        let took = started.elapsed();
        assert!(took < WATCHDOG, "{name}, call {k} ({what}) took {took:?}");
        assert!(
            !matches!(status, fmi2Status::fmi2Fatal | fmi2Status::fmi2Pending),
            "{name}, call {k}: {what} returned {status:?}: {:?}",
            messages(&name).last()
        );
        f.check_outputs_finite(&format!("call {k} ({what})"));
    }
    // fmi2FreeInstance frees the states the instance still owns (checked by valgrind in
    // tests/fmu/valgrind.rs); the Component's Drop calls it.
    steps
}

fn env(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn random_call_sequences_keep_the_fmu_sound() {
    let seeds = env("EDGT_FUZZ_SEEDS", 16);
    let calls = env("EDGT_FUZZ_CALLS", 600) as usize;
    let steps: usize = (1..=seeds).map(|seed| fuzz(seed, calls)).sum();
    eprintln!("fuzz: {seeds} seeds × {calls} calls, {steps} successful steps");
    // The sequences must reach the stepping state, or the oracle checks little.
    assert!(steps as u64 > 5 * seeds, "only {steps} successful steps");
}
