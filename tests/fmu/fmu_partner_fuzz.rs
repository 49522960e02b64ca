//! Seeded random call sequences over the propulsion partners (Engine, Propeller, Hull, in
//! process), aimed at their parameter corners: each range's ends, zero, the start value,
//! the smallest subnormals, values at and beside the breakpoints that tie variables together
//! (the engine's shaft speed at exactly its rated speed, at 60 % of it, at the firing and the
//! reversing speed, negative and zero; limit fractions equal to one another), with hostile
//! values (NaN, ±∞, out of range), communication steps from subnormal to 1e300, FMU states
//! (corrupted too), and calls in every state.
//!
//! The oracle after every call: no fmi2Fatal (a panic) and no fmi2Pending; no call slower than a
//! watchdog bound; a refused set changes no value; a refused fmi2DoStep leaves the time where it
//! was; whenever the variables can be read, every one is finite and every output inside its
//! declared range. `EDGT_FUZZ_SEEDS=N EDGT_FUZZ_CALLS=M cargo test --release --test
//! fmu_partner_fuzz` runs longer (seeds 1..=N per partner, M calls each).

use crate::inprocess;

use edgt::fmi2::core::variable::{Bound, Causality, VarType};
use edgt::fmi2::exports::*;
use edgt::fmi2::partner::Variable;
use edgt::fmi2::partner::{Kind, describe, variables};
use edgt::fmi2::types::*;
use inprocess::*;
use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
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

/// A resources/ directory that makes the library the partner `kind` (written once: the
/// tests run on several threads).
fn resources(kind: Kind) -> &'static Path {
    static D: [OnceLock<PathBuf>; 3] = [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    let i = Kind::ALL.iter().position(|&k| k == kind).unwrap();
    D[i].get_or_init(|| {
        let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("fmu_partner_fuzz")
            .join(kind.model_identifier())
            .join("resources");
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("partner.toml"), kind.resource_text()).unwrap();
        d
    })
}

fn instantiate_partner(kind: Kind, name: &str) -> Component {
    let cb = callbacks();
    let name = CString::new(name).unwrap();
    let guid = CString::new(describe(kind).1).unwrap();
    let uri = CString::new(format!("file://{}", resources(kind).display())).unwrap();
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            FMI2_FALSE,
            FMI2_TRUE,
        )
    };
    assert!(!c.is_null(), "the partner instantiates");
    Component(c)
}

fn bound(b: Bound, default: f64) -> f64 {
    b.value().unwrap_or(default)
}

struct Fuzz {
    rng: Rng,
    c: Component,
    name: String,
    vars: Vec<Variable>,
    reals: Vec<u32>,
    integers: Vec<u32>,
    /// The values this harness last set successfully (start values at first): the corners of
    /// one variable are taken relative to the others (the shaft at exactly the rated speed).
    mirror: HashMap<String, f64>,
    states: Vec<fmi2FMUstate>,
    time: f64,
}

impl Fuzz {
    fn mirrored(&self, name: &str) -> f64 {
        self.mirror.get(name).copied().unwrap_or(0.0)
    }

    /// A corner value for variable `v`, or now and then a hostile one.
    fn corner(&mut self, v: &Variable) -> f64 {
        let (lo, hi) = (bound(v.min, -1e300), bound(v.max, 1e300));
        let start = v.start.unwrap_or(0.0);
        if self.rng.chance(8) {
            return self.rng.pick(&[
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                lo - 1.0,
                hi * 2.0 + 1.0,
            ]);
        }
        let mut candidates = vec![
            lo,
            hi,
            0.0,
            start,
            -start,
            start * (1.0 + 1e-12),
            start * (1.0 - 1e-12),
            5e-324,
            -5e-324,
            lo + (hi - lo) * (self.rng.below(1001) as f64 / 1000.0),
        ];
        // Speeds tied to the engine's own speeds: at, beside and against them.
        if v.unit == Some("rad/s") {
            for key in ["rated_speed", "firing_speed", "reversing_speed"] {
                let w = self.mirrored(key);
                candidates.extend([w, -w, w * (1.0 + 1e-15), w * (1.0 - 1e-15)]);
            }
            let w = self.mirrored("rated_speed");
            candidates.extend([0.6 * w, -0.6 * w]);
        }
        // Limit fractions equal to a neighbour (flat or falling segments).
        if v.name.starts_with("torque_limit_") {
            for key in [
                "torque_limit_standstill",
                "torque_limit_60",
                "torque_limit_rated",
            ] {
                candidates.push(self.mirrored(key));
            }
        }
        let x = self.rng.pick(&candidates);
        if v.var_type == VarType::Integer {
            x.round()
        } else {
            x
        }
    }

    fn status_of_all(&self) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![0.0; self.reals.len()];
        let s = unsafe {
            fmi2GetReal(
                self.c.0,
                self.reals.as_ptr(),
                self.reals.len(),
                v.as_mut_ptr(),
            )
        };
        (s, v)
    }

    fn read_reals(&self) -> Option<Vec<f64>> {
        let (s, v) = self.status_of_all();
        (s == fmi2Status::fmi2OK).then_some(v)
    }

    /// Every real finite and every output inside its declared range, whenever readable.
    fn check_values(&self, context: &str) {
        let Some(values) = self.read_reals() else {
            return;
        };
        for (x, &vr) in values.iter().zip(&self.reals) {
            let v = &self.vars[vr as usize];
            assert!(
                x.is_finite(),
                "{}: {} = {x} behind fmi2OK after {context}",
                self.name,
                v.name
            );
            if v.is_output() {
                assert!(
                    v.check(*x).is_ok(),
                    "{}: output {} = {x} outside {} after {context}",
                    self.name,
                    v.name,
                    v.range_text()
                );
            }
        }
    }

    fn last_time(&self) -> Option<f64> {
        let mut t = 0.0;
        (unsafe { fmi2GetRealStatus(self.c.0, FMI2_LAST_SUCCESSFUL_TIME, &mut t) }
            == fmi2Status::fmi2OK)
            .then_some(t)
    }

    fn set(&mut self, integer: bool) -> (String, fmi2Status) {
        let pool = if integer { &self.integers } else { &self.reals };
        let n = 1 + self.rng.below(3) as usize;
        let vrs: Vec<u32> = (0..n)
            .map(|_| {
                if self.rng.chance(5) {
                    self.rng.pick(&[999, u32::MAX])
                } else {
                    pool[self.rng.below(pool.len() as u64) as usize]
                }
            })
            .collect();
        let values: Vec<f64> = vrs
            .iter()
            .map(|&vr| match self.vars.get(vr as usize) {
                Some(v) => {
                    let v = v.clone();
                    self.corner(&v)
                }
                None => 1.0,
            })
            .collect();
        let before = self.read_reals();
        let s = unsafe {
            if integer {
                let ints: Vec<i32> = values
                    .iter()
                    .map(|&x| {
                        if x.is_finite() {
                            x.clamp(i32::MIN as f64, i32::MAX as f64) as i32
                        } else {
                            i32::MAX
                        }
                    })
                    .collect();
                fmi2SetInteger(self.c.0, vrs.as_ptr(), n, ints.as_ptr())
            } else {
                fmi2SetReal(self.c.0, vrs.as_ptr(), n, values.as_ptr())
            }
        };
        if s == fmi2Status::fmi2OK {
            for (&vr, &x) in vrs.iter().zip(&values) {
                let name = self.vars[vr as usize].name.clone();
                self.mirror.insert(name, x);
            }
        } else if let (Some(a), Some(b)) = (before, self.read_reals()) {
            let same = a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits());
            assert!(same, "{}: a refused set changed values", self.name);
        }
        let names: Vec<String> = vrs
            .iter()
            .zip(&values)
            .map(|(&vr, x)| {
                let name = self.vars.get(vr as usize).map_or("?", |v| v.name.as_str());
                format!("{name} = {x}")
            })
            .collect();
        (format!("Set({})", names.join(", ")), s)
    }

    fn call(&mut self) -> (String, fmi2Status) {
        let c = self.c.0;
        let op = if self.rng.chance(60) {
            self.rng
                .pick(&[0, 1, 1, 2, 2, 3, 3, 3, 4, 5, 5, 5, 5, 5, 6, 7])
        } else {
            self.rng.below(13)
        };
        unsafe {
            match op {
                0 => {
                    let start = self.rng.pick(&[0.0, 0.0, 1e9, -1.0, f64::NAN]);
                    let stop = self.rng.pick(&[FMI2_FALSE, FMI2_TRUE]);
                    let s = fmi2SetupExperiment(c, FMI2_FALSE, 0.0, start, stop, 1e12);
                    if s == fmi2Status::fmi2OK {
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
                3 => self.set(false),
                4 => self.set(true),
                5 => {
                    let h = self.rng.pick(&[
                        1e-3,
                        1e-3,
                        1e-3,
                        1e-4,
                        0.05,
                        1.0,
                        5e-324,
                        0.0,
                        -1e-3,
                        1e6,
                        1e300,
                        f64::NAN,
                    ]);
                    let t = if self.rng.chance(90) {
                        self.time
                    } else {
                        self.time + 1.0
                    };
                    let before = self.last_time();
                    let s = fmi2DoStep(c, t, h, FMI2_TRUE);
                    let after = self.last_time();
                    if s == fmi2Status::fmi2Error {
                        assert_eq!(
                            before.map(f64::to_bits),
                            after.map(f64::to_bits),
                            "{}: a refused step moved the time",
                            self.name
                        );
                    }
                    if let Some(t) = after {
                        self.time = t;
                    }
                    (format!("DoStep(t = {t}, h = {h})"), s)
                }
                6 => {
                    let ints = self.integers.clone();
                    let mut out = vec![0; ints.len()];
                    (
                        "GetInteger".into(),
                        fmi2GetInteger(c, ints.as_ptr(), ints.len(), out.as_mut_ptr()),
                    )
                }
                7 => ("GetReal".into(), self.status_of_all().0),
                8 => {
                    let mut slot = std::ptr::null_mut();
                    let s = fmi2GetFMUstate(c, &mut slot);
                    if s == fmi2Status::fmi2OK {
                        self.states.push(slot);
                    }
                    ("GetFMUstate".into(), s)
                }
                9 => {
                    if self.states.is_empty() {
                        return ("SetFMUstate (none)".into(), fmi2Status::fmi2OK);
                    }
                    let st = self.rng.pick(&self.states);
                    let s = fmi2SetFMUstate(c, st);
                    if let (fmi2Status::fmi2OK, Some(t)) = (s, self.last_time()) {
                        self.time = t;
                    }
                    ("SetFMUstate".into(), s)
                }
                10 => {
                    if self.states.is_empty() {
                        return ("Serialize (none)".into(), fmi2Status::fmi2OK);
                    }
                    let st = self.rng.pick(&self.states);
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
                        bytes[i] ^= 1 << self.rng.below(8);
                    }
                    let mut slot = std::ptr::null_mut();
                    let s = fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut slot);
                    if s == fmi2Status::fmi2OK {
                        self.states.push(slot);
                    }
                    ("DeSerializeFMUstate".into(), s)
                }
                11 => {
                    let s = fmi2Reset(c);
                    if s == fmi2Status::fmi2OK {
                        self.time = 0.0;
                        self.mirror = start_values(&self.vars);
                    }
                    ("Reset".into(), s)
                }
                _ => ("Terminate".into(), fmi2Terminate(c)),
            }
        }
    }
}

fn start_values(vars: &[Variable]) -> HashMap<String, f64> {
    vars.iter()
        .filter_map(|v| v.start.map(|s| (v.name.clone(), s)))
        .collect()
}

/// One seeded sequence on one partner; returns how many steps succeeded.
fn fuzz(kind: Kind, seed: u64, calls: usize) -> usize {
    let vars = variables(kind);
    let of = |ty: VarType| -> Vec<u32> {
        vars.iter()
            .filter(|v| v.var_type == ty)
            .map(|v| v.value_reference)
            .collect()
    };
    let name = format!("partner-fuzz-{kind:?}-{seed}");
    let mut f = Fuzz {
        rng: Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1),
        c: instantiate_partner(kind, &name),
        name: name.clone(),
        reals: of(VarType::Real),
        integers: of(VarType::Integer),
        mirror: start_values(&vars),
        vars,
        states: Vec::new(),
        time: 0.0,
    };
    // Most sequences start from a parameter corner set before initialization.
    let parameters: Vec<Variable> = f
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .cloned()
        .collect();
    for _ in 0..f.rng.below(6) {
        let p = &parameters[f.rng.below(parameters.len() as u64) as usize];
        let x = f.corner(p);
        let vr = [p.value_reference];
        let s = unsafe {
            if p.var_type == VarType::Integer {
                let i = [x.clamp(i32::MIN as f64, i32::MAX as f64) as i32];
                fmi2SetInteger(f.c.0, vr.as_ptr(), 1, i.as_ptr())
            } else {
                fmi2SetReal(f.c.0, vr.as_ptr(), 1, [x].as_ptr())
            }
        };
        if s == fmi2Status::fmi2OK {
            f.mirror.insert(p.name.clone(), x);
        }
    }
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
        f.check_values(&format!("call {k} ({what})"));
    }
    steps
}

fn env(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn partner_parameter_corners_keep_the_fmus_sound() {
    let seeds = env("EDGT_FUZZ_SEEDS", 64);
    let calls = env("EDGT_FUZZ_CALLS", 600) as usize;
    for kind in Kind::ALL {
        let steps: usize = (1..=seeds).map(|seed| fuzz(kind, seed, calls)).sum();
        eprintln!("{kind:?}: {seeds} seeds × {calls} calls, {steps} successful steps");
        // The sequences must reach the stepping state, or the oracle checks little.
        assert!(
            steps as u64 > 10 * seeds,
            "{kind:?}: only {steps} successful steps"
        );
    }
}

/// The values of one grid axis: (variable, values).
type Axis = (&'static str, Vec<f64>);

/// Every combination of the axes on a fresh instance: set, initialize, read, step 1 ms five
/// times and once 50 ms. No fmi2Fatal, and whatever answers fmi2OK is finite and inside its
/// declared range; with `must_run` (a model whose outputs stay in range by construction)
/// every corner initializes and steps with fmi2OK. Returns how many instances stepped.
fn grid(kind: Kind, axes: &[Axis], must_run: bool) -> usize {
    let vars = variables(kind);
    let find = |name: &str| vars.iter().find(|v| v.name == name).unwrap().clone();
    let reals: Vec<u32> = vars
        .iter()
        .filter(|v| v.var_type == VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let total: usize = axes.iter().map(|a| a.1.len()).product();
    let mut stepped = 0;
    for n in 0..total {
        let mut rest = n;
        let point: Vec<(Variable, f64)> = axes
            .iter()
            .map(|(name, values)| {
                let x = values[rest % values.len()];
                rest /= values.len();
                (find(name), x)
            })
            .collect();
        let text: Vec<String> = point
            .iter()
            .map(|(v, x)| format!("{} = {x}", v.name))
            .collect();
        let name = format!("grid-{kind:?}-{n}");
        let c = instantiate_partner(kind, &name);
        let check = |status: fmi2Status, what: &str| {
            assert_ne!(
                status,
                fmi2Status::fmi2Fatal,
                "{what} at {}: {:?}",
                text.join(", "),
                messages(&name).last()
            );
            if status != fmi2Status::fmi2OK {
                return;
            }
            let mut out = vec![0.0; reals.len()];
            let s = unsafe { fmi2GetReal(c.0, reals.as_ptr(), reals.len(), out.as_mut_ptr()) };
            assert_ne!(
                s,
                fmi2Status::fmi2Fatal,
                "GetReal after {what} at {}",
                text.join(", ")
            );
            if s == fmi2Status::fmi2OK {
                for (x, &vr) in out.iter().zip(&reals) {
                    let v = &vars[vr as usize];
                    assert!(
                        x.is_finite(),
                        "{} = {x} after {what} at {}",
                        v.name,
                        text.join(", ")
                    );
                    if v.is_output() {
                        assert!(
                            v.check(*x).is_ok(),
                            "{} = {x} after {what} at {}",
                            v.name,
                            text.join(", ")
                        );
                    }
                }
            }
        };
        unsafe {
            for (v, x) in &point {
                let vr = [v.value_reference];
                let s = if v.var_type == VarType::Integer {
                    fmi2SetInteger(c.0, vr.as_ptr(), 1, [*x as i32].as_ptr())
                } else {
                    fmi2SetReal(c.0, vr.as_ptr(), 1, [*x].as_ptr())
                };
                assert_eq!(s, fmi2Status::fmi2OK, "{} = {x} is in range", v.name);
            }
            check(
                fmi2SetupExperiment(c.0, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                "SetupExperiment",
            );
            check(fmi2EnterInitializationMode(c.0), "EnterInitializationMode");
            let s = fmi2ExitInitializationMode(c.0);
            check(s, "ExitInitializationMode");
            assert!(
                !must_run || s == fmi2Status::fmi2OK,
                "ExitInitializationMode at {}: {:?}",
                text.join(", "),
                messages(&name).last()
            );
            if s != fmi2Status::fmi2OK {
                continue;
            }
            let mut t = 0.0;
            let mut ok = true;
            for h in [1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 0.05] {
                let s = fmi2DoStep(c.0, t, h, FMI2_TRUE);
                check(s, &format!("DoStep(t = {t}, h = {h})"));
                assert!(
                    !must_run || s == fmi2Status::fmi2OK,
                    "DoStep at {}: {:?}",
                    text.join(", "),
                    messages(&name).last()
                );
                if s != fmi2Status::fmi2OK {
                    ok = false;
                    break;
                }
                t += h;
            }
            stepped += ok as usize;
        }
    }
    stepped
}

/// The parameter corners of every partner as a full grid: range ends, zero and the start
/// value of the parameters that shape the model, against the inputs at the speeds the
/// engine's curve and clutch break at (exactly rated, 60 %, the firing and the reversing
/// speed, zero, negative, the range ends) and at subnormal and extreme inputs.
#[test]
fn every_parameter_corner_is_sound() {
    let var = |kind: Kind, name: &str| {
        variables(kind)
            .into_iter()
            .find(|v| v.name == name)
            .unwrap()
    };
    let corners = |kind: Kind, name: &str| {
        let v = var(kind, name);
        let (lo, hi) = (v.min.value().unwrap(), v.max.value().unwrap());
        let mut x = vec![lo, hi, v.start.unwrap()];
        if lo < 0.0 && hi > 0.0 {
            x.push(0.0);
        }
        x
    };
    let start = |kind: Kind, name: &str| var(kind, name).start.unwrap();
    let (rated, firing, reversing) = (
        start(Kind::Engine, "rated_speed"),
        start(Kind::Engine, "firing_speed"),
        start(Kind::Engine, "reversing_speed"),
    );
    let max = var(Kind::Engine, "shaft_speed").max.value().unwrap();
    let mut speeds = vec![0.0];
    for w in [rated, 0.6 * rated, firing, reversing, max] {
        speeds.extend([w, -w]);
    }
    let engine: Vec<Axis> = vec![
        (
            "torque_limit_standstill",
            corners(Kind::Engine, "torque_limit_standstill"),
        ),
        ("torque_limit_60", corners(Kind::Engine, "torque_limit_60")),
        (
            "torque_limit_rated",
            corners(Kind::Engine, "torque_limit_rated"),
        ),
        ("friction_torque", corners(Kind::Engine, "friction_torque")),
        ("shaft_speed", speeds),
        ("speed_set_point", vec![rated, -rated, 0.0]),
    ];
    let prop_max = var(Kind::Propeller, "shaft_speed").max.value().unwrap();
    let propeller: Vec<Axis> = vec![
        ("diameter", corners(Kind::Propeller, "diameter")),
        ("pitch_ratio", vec![0.5, 1.4]),
        ("blade_area_ratio", vec![0.3, 1.05]),
        ("blades", vec![2.0, 7.0]),
        (
            "shaft_speed",
            vec![
                0.0,
                5e-324,
                -5e-324,
                prop_max,
                -prop_max,
                start(Kind::Propeller, "shaft_speed"),
            ],
        ),
        ("ship_speed", vec![0.0, 100.0, -100.0, 5e-324]),
        ("immersion", vec![0.0, 1.0]),
    ];
    let hull: Vec<Axis> = vec![
        ("mass", corners(Kind::Hull, "mass")),
        ("design_speed", corners(Kind::Hull, "design_speed")),
        (
            "design_resistance",
            corners(Kind::Hull, "design_resistance"),
        ),
        ("thrust", vec![0.0, 1e8, -1e8, 5e-324]),
        ("initial_ship_speed", vec![0.0, 100.0, -100.0]),
    ];
    // The engine's outputs are bounded by its parameter ranges: every corner must run. The
    // propeller refuses operating points beyond its force ranges, the hull a runaway.
    for (kind, axes, must_run) in [
        (Kind::Engine, engine, true),
        (Kind::Propeller, propeller, false),
        (Kind::Hull, hull, false),
    ] {
        let total: usize = axes.iter().map(|a| a.1.len()).product();
        let stepped = grid(kind, &axes, must_run);
        eprintln!("{kind:?}: {total} corners, {stepped} stepped through 55 ms");
        assert!(stepped > 0, "{kind:?}: no corner stepped");
    }
}

/// The corners the issue named, deterministically: an engine whose limit curve falls to zero
/// at the rated speed (torque_limit_60 = 3, torque_limit_rated = 0), the shaft at exactly the
/// rated speed, through ExitInitializationMode, GetReal and DoStep: fmi2OK, finite.
#[test]
fn the_engine_corner_of_the_issue_is_ok() {
    let vars = variables(Kind::Engine);
    let vr = |name: &str| {
        vars.iter()
            .find(|v| v.name == name)
            .unwrap()
            .value_reference
    };
    let c = instantiate_partner(Kind::Engine, "issue-corner");
    let rated = vars
        .iter()
        .find(|v| v.name == "rated_speed")
        .unwrap()
        .start
        .unwrap();
    unsafe {
        let set = |name: &str, x: f64| {
            assert_eq!(
                fmi2SetReal(c.0, [vr(name)].as_ptr(), 1, [x].as_ptr()),
                fmi2Status::fmi2OK
            );
        };
        set("torque_limit_rated", 0.0);
        set("torque_limit_60", 3.0);
        set("shaft_speed", rated);
        assert_eq!(
            fmi2SetupExperiment(c.0, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c.0), fmi2Status::fmi2OK);
        let reals: Vec<u32> = vars
            .iter()
            .filter(|v| v.var_type == VarType::Real)
            .map(|v| v.value_reference)
            .collect();
        let mut t = 0.0;
        for _ in 0..50 {
            let mut out = vec![0.0; reals.len()];
            assert_eq!(
                fmi2GetReal(c.0, reals.as_ptr(), reals.len(), out.as_mut_ptr()),
                fmi2Status::fmi2OK
            );
            assert!(out.iter().all(|x| x.is_finite()));
            assert_eq!(fmi2DoStep(c.0, t, 1e-3, FMI2_TRUE), fmi2Status::fmi2OK);
            t += 1e-3;
        }
    }
}
