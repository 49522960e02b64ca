//! The importer harness of the FMU tests: the `fmi` crate unzips the .fmu, dlopens
//! binaries/linux64/EncasedDifferentialGearbox.so and calls its C functions (its C logger shim
//! formats the variadic messages and forwards them to the `log` crate, captured here).
//!
//! The FMU is packaged by the test itself (`edgt::package::package`) from the cdylib that cargo
//! builds with the library for this test run: `target/<profile>/deps/libedgt.so`, next to the
//! test executable. Packages go to `CARGO_TARGET_TMPDIR` (target/tmp).
//!
//! Needs libclang at build time (`apt-get install -y libclang-dev`): `fmi-sys` runs bindgen.
#![allow(dead_code)]

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::{FmiImport, FmiInstance};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

pub const ID: &str = "EncasedDifferentialGearbox";

use crate::capture;
pub use crate::capture::messages;

/// Installs the log capture (the importer's logger forwards to `log`).
pub fn init_log() {
    capture::install();
}

pub fn last_message(name: &str) -> String {
    messages(name).pop().unwrap_or_default()
}

// ---------------------------------------------------------------------------------------------
// Packaging and import.

pub use crate::common::library;

/// Packages `toml` into CARGO_TARGET_TMPDIR/fmu_tests/<tag>/.
pub fn package(tag: &str, toml: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("fmu_tests")
        .join(tag);
    edgt::package::package(toml, &library(), &dir, None).unwrap()
}

/// The propulsion partner `kind`, packaged once per test binary into
/// CARGO_TARGET_TMPDIR/fmu_tests/partners-<binary>/.
pub fn partner_fmu(kind: edgt::fmi2::partner::Kind) -> &'static Path {
    use edgt::fmi2::partner::Kind;
    static P: [OnceLock<PathBuf>; 3] = [OnceLock::new(), OnceLock::new(), OnceLock::new()];
    let i = Kind::ALL.iter().position(|&k| k == kind).unwrap();
    P[i].get_or_init(|| {
        let exe = std::env::current_exe().unwrap();
        let binary = exe.file_stem().unwrap().to_string_lossy().into_owned();
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join("fmu_tests")
            .join(format!("partners-{binary}"));
        edgt::package::package_partner(kind, &library(), &dir).unwrap()
    })
}

pub fn reference_fmu() -> &'static Path {
    static P: OnceLock<PathBuf> = OnceLock::new();
    P.get_or_init(|| package("reference", edgt::model::params::REFERENCE_TOML))
}

/// One import (one unzip, one dlopen) shared by the tests, which run on several threads.
pub fn import() -> &'static Fmi2Import {
    static I: OnceLock<Fmi2Import> = OnceLock::new();
    init_log();
    I.get_or_init(|| fmi::import::from_path(reference_fmu()).unwrap())
}

pub fn vrs() -> &'static HashMap<String, u32> {
    static V: OnceLock<HashMap<String, u32>> = OnceLock::new();
    V.get_or_init(|| {
        import()
            .model_description()
            .model_variables
            .variables
            .iter()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect()
    })
}

pub fn vr(name: &str) -> u32 {
    *vrs()
        .get(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// Real outputs in model-description order.
pub fn output_names() -> Vec<String> {
    import()
        .model_description()
        .model_variables
        .variables
        .iter()
        .filter(|v| {
            v.causality == fmi::fmi2::schema::Causality::Output
                && matches!(v.elem, fmi::fmi2::schema::ScalarVariableElement::Real(_))
        })
        .map(|v| v.name.clone())
        .collect()
}

pub fn new_instance(name: &str) -> InstanceCS {
    import().instantiate_cs(name, false, true).unwrap()
}

pub fn init(inst: &mut InstanceCS) {
    FmiInstance::enter_initialization_mode(inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(inst).unwrap();
}

pub fn get(inst: &mut InstanceCS, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(name)], &mut v).unwrap();
    v[0]
}

pub fn set(inst: &mut InstanceCS, name: &str, v: f64) -> Result<Fmi2Res, Fmi2Error> {
    inst.set_real(&[vr(name)], &[v])
}

pub fn outputs(inst: &mut InstanceCS) -> Vec<f64> {
    let names = output_names();
    let refs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let mut v = vec![0.0; refs.len()];
    inst.get_real(&refs, &mut v).unwrap();
    v
}

pub fn is_error<T>(r: Result<T, Fmi2Error>) -> bool {
    matches!(r, Err(Fmi2Error::Error))
}

/// Steps n times by h from t, asserting fmi2OK.
pub fn run(inst: &mut InstanceCS, t: &mut f64, h: f64, n: usize) {
    for _ in 0..n {
        inst.do_step(*t, h, true).unwrap();
        *t += h;
    }
}

pub fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}
