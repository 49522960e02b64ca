//! The propulsion partners as packaged FMUs (Engine.fmu, Propeller.fmu, Hull.fmu) through the
//! `fmi` importer, and the OSP-IS model descriptions of all four FMUs: they validate against the
//! OSP-IS schema (tests/data/osp, with xmllint; skipped with a message without it), name only
//! variables that exist with the unit they carry, and pair an input with an output in every
//! port.

use crate::importer;

use edgt::fmi2::core::osp::{self, Port};
use edgt::fmi2::gearbox::PORTS as GEARBOX_PORTS;
use edgt::fmi2::partner::Kind;
use edgt::fmi2::partner::ports as partner_ports;
use edgt::model::params::REFERENCE_TOML;
use edgt::propulsion::hull::HullParams;
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, Fmi2ModelDescription, ScalarVariableElement};
use fmi::traits::{FmiImport, FmiInstance, FmiStatus};
use importer::{ID, bits, init_log, last_message, partner_fmu};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::str::FromStr;
use std::sync::OnceLock;

fn import(kind: Kind) -> &'static Fmi2Import {
    static I: [OnceLock<Fmi2Import>; 3] = [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    init_log();
    let i = Kind::ALL.iter().position(|&k| k == kind).unwrap();
    I[i].get_or_init(|| fmi::import::from_path(partner_fmu(kind)).unwrap())
}

fn refs(kind: Kind) -> HashMap<String, u32> {
    import(kind)
        .model_description()
        .model_variables
        .variables
        .iter()
        .map(|v| (v.name.clone(), v.value_reference))
        .collect()
}

struct Partner {
    inst: InstanceCS,
    refs: HashMap<String, u32>,
}

impl Partner {
    fn new(kind: Kind, name: &str) -> Partner {
        Partner {
            inst: import(kind).instantiate_cs(name, false, true).unwrap(),
            refs: refs(kind),
        }
    }
    fn vr(&self, name: &str) -> u32 {
        *self
            .refs
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }
    fn get(&mut self, name: &str) -> f64 {
        let mut v = [0.0];
        let r = self.vr(name);
        if self.inst.get_real(&[r], &mut v).is_err() {
            panic!("get {name}: {}", last_message(self.inst.name()));
        }
        v[0]
    }
    fn get_integer(&mut self, name: &str) -> i32 {
        let mut v = [0];
        let r = self.vr(name);
        if self.inst.get_integer(&[r], &mut v).is_err() {
            panic!("get {name}: {}", last_message(self.inst.name()));
        }
        v[0]
    }
    fn set(&mut self, name: &str, v: f64) -> Result<(), Fmi2Error> {
        let r = self.vr(name);
        self.inst.set_real(&[r], &[v]).map(|_| ())
    }
    fn set_integer(&mut self, name: &str, v: i32) -> Result<(), Fmi2Error> {
        let r = self.vr(name);
        self.inst.set_integer(&[r], &[v]).map(|_| ())
    }
    /// fmi2LastSuccessfulTime.
    fn last_time(&mut self) -> f64 {
        self.inst.last_successful_time().unwrap()
    }
    fn init(&mut self) {
        FmiInstance::enter_initialization_mode(&mut self.inst, None, 0.0, None).unwrap();
        FmiInstance::exit_initialization_mode(&mut self.inst).unwrap();
    }
    fn outputs(&mut self, kind: Kind) -> Vec<f64> {
        let names: Vec<(String, bool)> = import(kind)
            .model_description()
            .model_variables
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| {
                let integer = matches!(v.elem, ScalarVariableElement::Integer(_));
                (v.name.clone(), integer)
            })
            .collect();
        names
            .iter()
            .map(|(n, integer)| {
                if *integer {
                    self.get_integer(n) as f64
                } else {
                    self.get(n)
                }
            })
            .collect()
    }
}

/// The engine FMU governs an inertia with a propeller load that the test integrates (the
/// master's side of a coupling): the PI removes the speed error (integral action, closed
/// loop), a set-point change moves the speed there, and stopping cuts the torque to zero.
#[test]
fn the_engine_fmu_governs_a_shaft() {
    let mut e = Partner::new(Kind::Engine, "engine");
    e.init();
    let rated = e.get("rated_speed");
    let torque_rated = e.get("rated_power") / rated;
    let (j, h) = (25.0, 1e-3);
    let k = torque_rated / (rated * rated);
    let mut w = rated;
    let mut t = 0.0;
    let mut run = |e: &mut Partner, w: &mut f64, seconds: f64| {
        for _ in 0..(seconds / h).round() as usize {
            e.set("shaft_speed", *w).unwrap();
            e.inst.do_step(t, h, true).unwrap();
            t += h;
            let torque = e.get("torque");
            *w += h * (torque - k * *w * w.abs()) / j;
        }
    };
    run(&mut e, &mut w, 1.0);
    assert!((w - rated).abs() < 1e-6 * rated, "held rated: {w}");
    assert_eq!(e.get_integer("gear"), 1, "ahead");
    // A lower set-point cuts the fuel: the engine brakes with at most its friction torque
    // (friction_torque × rated torque, the braking_limit output) while the load slows the shaft.
    e.set("speed_set_point", 0.8 * rated).unwrap();
    let friction = e.get("friction_torque") * torque_rated;
    let mut least: f64 = 0.0;
    for _ in 0..1000 {
        run(&mut e, &mut w, 1e-3);
        least = least.min(e.get("torque"));
        assert!(e.get("torque") >= -friction * (1.0 + 1e-12));
        assert_eq!(e.get("braking_limit"), friction);
    }
    assert!(least < -0.9 * friction, "the fuel was cut: {least}");
    run(&mut e, &mut w, 14.0);
    assert!((w - 0.8 * rated).abs() < 1e-4 * rated, "new set-point: {w}");
    assert!((e.get("torque") - k * w * w).abs() < 1e-3 * torque_rated);
    // The torque limit reported is the curve at the shaft speed (0.8 between 0.6 → 1.0 and
    // 1.0 → 1.1: 1.05 × rated).
    assert!((e.get("torque_limit") - 1.05 * torque_rated).abs() < 1e-9 * torque_rated);
    e.inst.set_integer(&[e.vr("run")], &[0]).unwrap();
    run(&mut e, &mut w, 0.01);
    assert_eq!(e.get("torque"), 0.0);
}

/// A crash stop of the engine FMU on an inertia with a propeller law Q = k ω|ω| (the master's
/// side integrates it): on the reversed set-point the gear output goes ahead → neutral →
/// astern, the torque is zero in neutral for the reversing delay (2 s, the shaft still faster
/// than the reversing speed), and the shaft ends astern at the set-point (the PI's zero
/// offset); running ahead the torque never brakes beyond the friction torque.
#[test]
fn the_engine_fmu_reverses_through_neutral() {
    let mut e = Partner::new(Kind::Engine, "crash-stop");
    e.init();
    let rated = e.get("rated_speed");
    let torque_rated = e.get("rated_power") / rated;
    let friction = e.get("friction_torque") * torque_rated;
    let delay = e.get("reversing_delay");
    let (j, h) = (25.0, 1e-3);
    let k = torque_rated / (rated * rated);
    let (mut w, mut t) = (rated, 0.0);
    e.set("speed_set_point", -rated).unwrap();
    let mut gears = vec![e.get_integer("gear")];
    let mut neutral_steps = 0;
    for _ in 0..30_000 {
        e.set("shaft_speed", w).unwrap();
        e.inst.do_step(t, h, true).unwrap();
        t += h;
        let (torque, gear) = (e.get("torque"), e.get_integer("gear"));
        if gear == 0 {
            assert_eq!(torque, 0.0);
            neutral_steps += 1;
        }
        if w > 0.0 && gear == 1 {
            assert!(torque >= -friction);
        }
        if gears.last() != Some(&gear) {
            gears.push(gear);
        }
        w += h * (torque - k * w * w.abs()) / j;
    }
    assert_eq!(gears, [1, 0, -1]);
    assert!(
        (neutral_steps as f64 * h - delay).abs() <= 2.0 * h,
        "{neutral_steps} steps in neutral"
    );
    assert!(
        (w + rated).abs() < 1e-3 * rated,
        "astern at the set-point: {w}"
    );
}

/// Issue: a limit curve falling to zero at the rated speed (torque_limit_60 = 3,
/// torque_limit_rated = 0, both in range) with the shaft at exactly the rated speed made the
/// limit −1.4e-12 N·m by rounding and `clamp` panicked (fmi2Fatal). Now initialization, every
/// read and the steps return fmi2OK with finite outputs there, and at zero and astern speeds.
#[test]
fn a_limit_curve_falling_to_zero_is_legal() {
    for speed in [1.0, 0.6, 0.0, -1.0] {
        let name = format!("limit-zero-{speed}");
        let mut e = Partner::new(Kind::Engine, &name);
        e.set("torque_limit_60", 3.0).unwrap();
        e.set("torque_limit_rated", 0.0).unwrap();
        // The start value of rated_speed (3000 r/min), the same number bit for bit.
        let rated = 3000.0 * std::f64::consts::PI / 30.0;
        e.set("shaft_speed", speed * rated).unwrap();
        e.set("speed_set_point", rated).unwrap();
        e.init();
        let mut t = 0.0;
        for _ in 0..100 {
            e.inst.do_step(t, 1e-3, true).unwrap_or_else(|err| {
                panic!("{name}: {err:?}: {}", last_message(&name));
            });
            t += 1e-3;
            let out = e.outputs(Kind::Engine);
            assert!(out.iter().all(|x| x.is_finite()), "{name}: {out:?}");
            assert!(e.get("torque_limit") >= 0.0);
        }
        if speed == 1.0 {
            assert_eq!(e.get("torque_limit"), 0.0);
        }
    }
}

/// The bounded-work rule of the gearbox (max_internal_steps): an engine or hull step that
/// needs more internal steps of 1 ms than the cap is refused with fmi2Error before it starts,
/// the message naming the need and the cap; the time does not move and the instance steps on.
#[test]
fn partner_steps_beyond_the_cap_are_refused_before_they_start() {
    for kind in [Kind::Engine, Kind::Hull] {
        let name = format!("cap-{kind:?}");
        let mut p = Partner::new(kind, &name);
        p.init();
        p.inst.do_step(0.0, 1e-3, true).unwrap();
        let cap = p.get_integer("max_internal_steps");
        assert_eq!(cap, 10_000_000);
        for (h, need) in [(1e6, "1e9 internal steps"), (1e300, "internal steps")] {
            assert!(matches!(
                p.inst.do_step(1e-3, h, true),
                Err(Fmi2Error::Error)
            ));
            let m = last_message(&name);
            assert!(
                m.contains(need) && m.contains("max_internal_steps = 1e7"),
                "{m}"
            );
            assert_eq!(p.last_time(), 1e-3, "the time did not move");
        }
        p.inst.do_step(1e-3, 1e-3, true).unwrap();
        // A cap of 10: 10 ms pass, 11 ms not.
        let mut small = Partner::new(kind, &format!("{name}-small"));
        small.set_integer("max_internal_steps", 10).unwrap();
        small.init();
        small.inst.do_step(0.0, 0.01, true).unwrap();
        assert!(small.inst.do_step(0.01, 0.011, true).is_err());
        assert!(last_message(&format!("{name}-small")).contains("needs 11 internal steps"));
    }
}

/// The hull keeps its declared ship_speed range (the propeller's input range): a thrust that
/// would drive it beyond 100 m/s (1e8 N on the default 300 t hull: equilibrium √(T/c) =
/// 347 m/s) ends the step with fmi2Discard at the last good internal step, never a speed
/// outside the range.
#[test]
fn the_hull_keeps_its_speed_range() {
    let name = "hull-runaway";
    let mut hull = Partner::new(Kind::Hull, name);
    hull.init();
    hull.set("thrust", 1e8).unwrap();
    let mut t = 0.0;
    let failed = loop {
        match hull.inst.do_step(t, 0.1, true) {
            Ok(_) => t += 0.1,
            Err(e) => break e,
        }
        assert!(hull.get("ship_speed") <= 100.0);
        assert!(t < 100.0, "no runaway");
    };
    assert!(matches!(failed, Fmi2Error::Discard), "{failed:?}");
    let m = last_message(name);
    assert!(
        m.contains("speed range 100 m/s") && m.contains("347"),
        "{m}"
    );
    let v = hull.get("ship_speed");
    assert!(v.is_finite() && v <= 100.0 && v > 99.0, "{v}");
    let last = hull.last_time();
    assert!(last >= t && last < t + 0.1, "{last}");
}

/// The propeller keeps its declared torque and thrust ranges (the gearbox's load_torque and
/// the hull's thrust ranges): an operating point beyond them (the largest diameter at the
/// largest shaft speed: ρn²D⁵K_Q ≈ 10¹⁵ N·m) is refused with fmi2Error naming the output and
/// its range, and the instance goes on once the inputs are back in range.
#[test]
fn the_propeller_refuses_an_operating_point_beyond_its_ranges() {
    let name = "propeller-extreme";
    let mut p = Partner::new(Kind::Propeller, name);
    p.set("diameter", 20.0).unwrap();
    p.set("shaft_speed", 2e4).unwrap();
    FmiInstance::enter_initialization_mode(&mut p.inst, None, 0.0, None).unwrap();
    assert!(FmiInstance::exit_initialization_mode(&mut p.inst).is_err());
    let m = last_message(name);
    assert!(
        m.contains("torque = ") && m.contains("-1e9 <= value <= 1e9"),
        "{m}"
    );
    p.set("shaft_speed", 1.0).unwrap();
    FmiInstance::exit_initialization_mode(&mut p.inst).unwrap();
    assert!(p.get("torque").abs() < 1e9);
    p.set("shaft_speed", 2e4).unwrap();
    assert!(p.inst.do_step(0.0, 1e-3, true).is_err());
    assert_eq!(p.last_time(), 0.0);
    p.set("shaft_speed", 1.0).unwrap();
    p.inst.do_step(0.0, 1e-3, true).unwrap();
}

/// The hull FMU integrates what `HullParams::step` integrates (the library is the model):
/// the same speeds to round-off, with internal steps of at most 1 ms in a longer
/// communication step.
#[test]
fn the_hull_fmu_is_the_library_hull() {
    let mut hull = Partner::new(Kind::Hull, "hull");
    hull.set("initial_ship_speed", 0.0).unwrap();
    hull.init();
    assert_eq!(hull.get("ship_speed"), 0.0);
    let p = HullParams {
        mass: hull.get("mass"),
        added_mass_fraction: hull.get("added_mass_fraction"),
        design_speed: hull.get("design_speed"),
        design_resistance: hull.get("design_resistance"),
    };
    let thrust = 0.7 * p.design_resistance;
    let (mut v, mut t) = (0.0, 0.0);
    for _ in 0..50 {
        hull.set("thrust", thrust).unwrap();
        hull.inst.do_step(t, 0.1, true).unwrap();
        t += 0.1;
        for _ in 0..100 {
            v = p.step(v, thrust, 1e-3);
        }
        assert!((hull.get("ship_speed") - v).abs() <= 1e-12 * v.max(1.0));
    }
    assert!((hull.get("resistance") - p.resistance(v)).abs() < 1e-9 * p.design_resistance);
}

/// The propeller FMU is algebraic: its outputs follow the inputs at once, before any step
/// (declared as direct feedthrough in the model description).
#[test]
fn the_propeller_fmu_answers_at_once() {
    let mut prop = Partner::new(Kind::Propeller, "propeller");
    prop.init();
    prop.set("shaft_speed", 20.0).unwrap();
    prop.set("ship_speed", 5.0).unwrap();
    let q20 = prop.get("torque");
    prop.set("shaft_speed", 30.0).unwrap();
    let q30 = prop.get("torque");
    assert!(q30 > q20 && q20 > 0.0);
    prop.set("immersion", 0.0).unwrap();
    assert_eq!(prop.get("torque"), 0.0);
    assert_eq!(prop.get("thrust"), 0.0);
    let md = import(Kind::Propeller).model_description();
    let index_of = |name: &str| {
        md.model_variables
            .variables
            .iter()
            .position(|v| v.name == name)
            .unwrap() as u32
            + 1
    };
    let torque = md
        .model_structure
        .outputs
        .unknowns
        .iter()
        .find(|u| u.index == index_of("torque"))
        .unwrap();
    assert!(torque.dependencies.contains(&index_of("shaft_speed")));
}

/// Every partner keeps the gearbox's FMI behaviour: outputs and calculated quantities cannot be
/// set, fixed parameters only before initialization, values outside their range are refused
/// with the range named, and FMU states (also serialized) continue bit-identically.
#[test]
fn partners_refuse_bad_calls_and_restore_states() {
    for kind in Kind::ALL {
        let name = format!("rules-{kind:?}");
        let mut p = Partner::new(kind, &name);
        let (parameter, input, output) = match kind {
            Kind::Engine => ("governor_gain", "speed_set_point", "torque"),
            Kind::Propeller => ("diameter", "shaft_speed", "thrust"),
            Kind::Hull => ("mass", "thrust", "ship_speed"),
        };
        assert!(matches!(p.set(parameter, -1.0), Err(Fmi2Error::Error)));
        assert!(
            last_message(&name).contains(parameter),
            "{}",
            last_message(&name)
        );
        p.init();
        assert!(matches!(p.set(output, 1.0), Err(Fmi2Error::Error)));
        assert!(matches!(p.set(parameter, 2.0), Err(Fmi2Error::Error)));
        assert!(last_message(&name).contains("fixed parameter"));
        assert!(matches!(p.set(input, f64::NAN), Err(Fmi2Error::Error)));
        let start = p.get(input);
        let mut t = 0.0;
        let step = |p: &mut Partner, n: usize, t: &mut f64| {
            for k in 0..n {
                p.set(input, start * (1.0 + 0.01 * k as f64)).unwrap();
                p.inst.do_step(*t, 1e-3, true).unwrap();
                *t += 1e-3;
            }
        };
        step(&mut p, 20, &mut t);
        let saved = p.inst.get_fmu_state().unwrap();
        let t_saved = t;
        step(&mut p, 30, &mut t);
        let a = p.outputs(kind);
        assert!(p.inst.set_fmu_state(&saved).ok().is_ok());
        let mut t = t_saved;
        step(&mut p, 30, &mut t);
        assert_eq!(bits(&p.outputs(kind)), bits(&a), "{kind:?}");
        let bytes = p.inst.serialize_fmu_state(&saved).unwrap();
        let mut other = Partner::new(kind, &format!("{name}-other"));
        let restored = other.inst.deserialize_fmu_state(&bytes).unwrap();
        assert!(other.inst.set_fmu_state(&restored).ok().is_ok());
        let mut t = t_saved;
        step(&mut other, 30, &mut t);
        assert_eq!(bits(&other.outputs(kind)), bits(&a), "{kind:?} serialized");
        // A gearbox state is not a partner state.
        let mut corrupt = bytes.clone();
        let last = corrupt.len() - 1;
        corrupt[last] ^= 0x55;
        assert!(other.inst.deserialize_fmu_state(&corrupt).is_err());
    }
}

// ---------------------------------------------------------------------------------------------
// OSP-IS model descriptions.

fn schema() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/osp/OspModelDescription-1.0.1.xsd")
}

fn have_xmllint() -> bool {
    Command::new("xmllint")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// The attribute values of `attribute` in `text`, in order (the files are flat and written
/// by us: a scan is enough).
fn attributes(text: &str, attribute: &str) -> Vec<String> {
    let key = format!(" {attribute}=\"");
    text.match_indices(&key)
        .map(|(i, _)| {
            let rest = &text[i + key.len()..];
            rest[..rest.find('"').unwrap()].to_string()
        })
        .collect()
}

fn model_description_text(fmu: &Path) -> String {
    let file = std::fs::File::open(fmu).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut xml)
        .unwrap();
    xml
}

fn model_description(fmu: &Path) -> Fmi2ModelDescription {
    Fmi2ModelDescription::from_str(&model_description_text(fmu)).unwrap()
}

/// The unit attribute of a variable's <Real> element (the importer's schema drops it).
fn unit_of(xml: &str, name: &str) -> Option<String> {
    let at = xml.find(&format!("<ScalarVariable name=\"{name}\""))?;
    let rest = &xml[at..];
    let real = &rest[rest.find("<Real")?..];
    let element = &real[..real.find('>')?];
    attributes(element, "unit").into_iter().next()
}

fn check_osp(fmu: &Path, model_name: &str, ports: &[Port]) {
    let osp_path = fmu.with_file_name(osp::file_name(model_name));
    let text = std::fs::read_to_string(&osp_path)
        .unwrap_or_else(|e| panic!("{} beside the .fmu: {e}", osp_path.display()));
    let xml = model_description_text(fmu);
    let md = model_description(fmu);
    assert_eq!(
        md.model_name, model_name,
        "the file is named after modelName"
    );
    if have_xmllint() {
        let out = Command::new("xmllint")
            .args(["--noout", "--schema"])
            .arg(schema())
            .arg(&osp_path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}: {}",
            osp_path.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    } else {
        eprintln!(
            "SKIPPED the XSD part: xmllint is not installed (build/system-deps installs libxml2-utils)"
        );
    }
    let variables: HashMap<&str, &fmi::fmi2::schema::ScalarVariable> = md
        .model_variables
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v))
        .collect();
    let unit_names: Vec<String> = md
        .unit_definitions
        .as_ref()
        .map(|u| u.units.iter().map(|u| u.name.clone()).collect())
        .unwrap_or_default();
    let (names, units) = (attributes(&text, "ref"), attributes(&text, "unit"));
    assert_eq!(names.len(), 2 * ports.len());
    for (name, unit) in names.iter().zip(&units) {
        let _v = variables
            .get(name.as_str())
            .unwrap_or_else(|| panic!("{model_name}: {name} is not a variable of the FMU"));
        assert!(
            unit_names.contains(unit),
            "{model_name}: unit {unit} is not defined"
        );
        assert!(
            text.contains(&format!("ref=\"{name}\" unit=\"{unit}\"")),
            "{model_name}: {name}"
        );
    }
    // Every port: one input and one output (the OSP-IS rule the XSD leaves to its validator).
    for p in ports {
        let (effort, flow) = (variables[p.effort], variables[p.flow]);
        let pair = [effort.causality.clone(), flow.causality.clone()];
        assert!(
            pair.contains(&Causality::Input) && pair.contains(&Causality::Output),
            "{model_name}: port {} pairs {:?}",
            p.name,
            pair
        );
        // The unit named in the OSP file is the variable's own unit.
        for variable in [p.effort, p.flow] {
            let i = names.iter().position(|n| n == variable).unwrap();
            assert_eq!(
                unit_of(&xml, variable).as_deref(),
                Some(units[i].as_str()),
                "{model_name}: {variable}"
            );
        }
    }
}

#[test]
fn osp_model_descriptions_validate_and_name_real_variables() {
    let gearbox = importer::package("osp", REFERENCE_TOML);
    check_osp(&gearbox, ID, &GEARBOX_PORTS);
    for kind in Kind::ALL {
        check_osp(
            partner_fmu(kind),
            kind.model_identifier(),
            partner_ports(kind),
        );
    }
    // A connection of two ports joins an output to an input each way: the chain's ports fit.
    let causality = |fmu: &Path, name: &str| {
        model_description(fmu)
            .model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap()
            .causality
            .clone()
    };
    let chain = [
        (
            partner_fmu(Kind::Engine),
            partner_ports(Kind::Engine)[0],
            gearbox.as_path(),
            GEARBOX_PORTS[0],
        ),
        (
            gearbox.as_path(),
            GEARBOX_PORTS[1],
            partner_fmu(Kind::Propeller),
            partner_ports(Kind::Propeller)[0],
        ),
        (
            partner_fmu(Kind::Propeller),
            partner_ports(Kind::Propeller)[1],
            partner_fmu(Kind::Hull),
            partner_ports(Kind::Hull)[0],
        ),
    ];
    for (a, pa, b, pb) in chain {
        assert_ne!(
            causality(a, pa.effort),
            causality(b, pb.effort),
            "{} ↔ {}",
            pa.name,
            pb.name
        );
        assert_ne!(
            causality(a, pa.flow),
            causality(b, pb.flow),
            "{} ↔ {}",
            pa.name,
            pb.name
        );
        assert_eq!(pa.kind, pb.kind);
    }
}

// ---------------------------------------------------------------------------------------------
// Ranges of connected variables.

/// The declared range [min, max] of a variable in a modelDescription.xml text (±∞ where the
/// attribute is absent).
fn range_of(xml: &str, name: &str) -> (f64, f64) {
    let at = xml
        .find(&format!("<ScalarVariable name=\"{name}\""))
        .unwrap_or_else(|| panic!("no variable {name}"));
    let rest = &xml[at..];
    let element = &rest[rest
        .find("<Real")
        .or_else(|| rest.find("<Integer"))
        .unwrap()..];
    let element = &element[..element.find('>').unwrap()];
    let bound = |key: &str, default: f64| {
        attributes(element, key)
            .first()
            .map_or(default, |v| v.parse::<f64>().unwrap())
    };
    (bound("min", f64::NEG_INFINITY), bound("max", f64::INFINITY))
}

/// Issue: the hull's ship_speed reached 347 m/s while the propeller accepts at most 100. For
/// every VariableGroupConnection of examples/propulsion/OspSystemStructure.xml (the chain both
/// masters run), each output's declared range lies inside the range of the input it feeds (so
/// a master never hands an input a value it must refuse), with the same unit; the partners keep
/// their output ranges (tests above and the fuzzer).
#[test]
fn connected_outputs_stay_inside_the_inputs_they_feed() {
    let structure = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/propulsion/OspSystemStructure.xml"),
    )
    .unwrap();
    let gearbox = importer::reference_fmu();
    let source = |simulator: &str| -> (PathBuf, &'static [Port]) {
        let at = structure
            .find(&format!("<Simulator name=\"{simulator}\""))
            .unwrap();
        let element = &structure[at..at + structure[at..].find('>').unwrap()];
        let file = attributes(element, "source").remove(0);
        if file == format!("{ID}.fmu") {
            return (gearbox.to_path_buf(), &GEARBOX_PORTS);
        }
        let kind = Kind::ALL
            .into_iter()
            .find(|k| file == format!("{}.fmu", k.model_identifier()))
            .unwrap_or_else(|| panic!("{file} is not one of the packaged FMUs"));
        (partner_fmu(kind).to_path_buf(), partner_ports(kind))
    };
    let groups: Vec<(String, String)> = structure
        .match_indices("<VariableGroup ")
        .map(|(i, _)| {
            let element = &structure[i..i + structure[i..].find('>').unwrap()];
            (
                attributes(element, "simulator").remove(0),
                attributes(element, "name").remove(0),
            )
        })
        .collect();
    assert_eq!(groups.len(), 6, "three connections of two groups");
    let mut checked = 0;
    for pair in groups.chunks(2) {
        let ends: Vec<(String, Port, String)> = pair
            .iter()
            .map(|(simulator, group)| {
                let (fmu, ports) = source(simulator);
                let port = *ports.iter().find(|p| p.name == group).unwrap();
                (simulator.clone(), port, model_description_text(&fmu))
            })
            .collect();
        let (a, b) = (&ends[0], &ends[1]);
        for (va, vb) in [(a.1.effort, b.1.effort), (a.1.flow, b.1.flow)] {
            let causality = |xml: &str, name: &str| {
                Fmi2ModelDescription::from_str(xml)
                    .unwrap()
                    .model_variables
                    .variables
                    .iter()
                    .find(|v| v.name == name)
                    .unwrap()
                    .causality
                    .clone()
            };
            let ((src, out, out_xml), (dst, inp, in_xml)) =
                if causality(&a.2, va) == Causality::Output {
                    ((&a.0, va, &a.2), (&b.0, vb, &b.2))
                } else {
                    ((&b.0, vb, &b.2), (&a.0, va, &a.2))
                };
            assert_eq!(causality(in_xml, inp), Causality::Input, "{dst}.{inp}");
            assert_eq!(
                unit_of(out_xml, out),
                unit_of(in_xml, inp),
                "{src}.{out} -> {dst}.{inp}"
            );
            let (o, i) = (range_of(out_xml, out), range_of(in_xml, inp));
            assert!(
                o.0 >= i.0 && o.1 <= i.1,
                "{src}.{out} in [{}, {}] feeds {dst}.{inp} in [{}, {}]",
                o.0,
                o.1,
                i.0,
                i.1
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 6);
}
