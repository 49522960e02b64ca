//! Helpers shared by the integration tests.
#![allow(dead_code)]

use serde_json::Value;
use std::process::Command;

/// Runs the `edgt` command in the package directory: (exit status, stdout as JSON or Null, stderr).
pub fn edgt(args: &[&str]) -> (i32, Value, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_edgt"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run edgt");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    (
        out.status.code().unwrap_or(-1),
        serde_json::from_str(&stdout).unwrap_or(Value::Null),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

/// A deliberately unstable parameter set: nearly centred, very loose planet bearings
/// (ε = 0.01, ψ = 5 ‰) whose cross-coupled film destabilises the train at 6000 r/min.
pub const UNSTABLE_OVERRIDES: [&str; 4] = [
    "differential.planet_bearing.eccentricity=0.01",
    "differential.planet_bearing.clearance_ratio=0.005",
    "encased.planet_bearing.eccentricity=0.01",
    "encased.planet_bearing.clearance_ratio=0.005",
];

/// A set whose instability the time integration shows as a divergence: at ψ = 5 ‰ the growing
/// whirl separates the meshes and settles into rattle inside the backlash, at ψ = 2 % (and
/// ε = 0.01) it grows beyond the 10 mm deflection limit within 0.2 s at 6000 r/min.
pub const DIVERGENT_OVERRIDES: [&str; 4] = [
    "differential.planet_bearing.eccentricity=0.01",
    "differential.planet_bearing.clearance_ratio=0.02",
    "encased.planet_bearing.eccentricity=0.01",
    "encased.planet_bearing.clearance_ratio=0.02",
];

/// The divergent set as `--set` arguments.
pub fn divergent_args() -> Vec<&'static str> {
    DIVERGENT_OVERRIDES
        .iter()
        .flat_map(|o| ["--set", o])
        .collect()
}

/// The unstable set as `--set` arguments.
pub fn unstable_args() -> Vec<&'static str> {
    UNSTABLE_OVERRIDES
        .iter()
        .flat_map(|o| ["--set", o])
        .collect()
}

/// The reference gearbox with overrides.
pub fn gearbox_with(overrides: &[&str]) -> edgt::model::Gearbox {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    edgt::model::Gearbox::from_toml_str(edgt::model::params::REFERENCE_TOML, &o)
        .expect("valid overrides")
}

/// |a − b| / |b| (b = 0 is treated as 1e-300).
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

/// The cdylib cargo built with the library for this test run: `target/<profile>/deps/libedgt.so`,
/// next to the test executable (only `cargo build` copies it up, so that copy may be stale).
pub fn library() -> std::path::PathBuf {
    let lib = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .join("libedgt.so");
    assert!(
        lib.exists(),
        "{} is missing: cargo builds it with the library (crate-type cdylib)",
        lib.display()
    );
    lib
}

/// The time-integrated steady state of an assembled operating point: settled for ten decay
/// times of the slowest damped mode (docs/model.md §0.1 decision 11), then the mesh statistics
/// over 200 encased mesh periods, Hann-weighted against slow combination-tone beats.
pub fn settled_statistics(
    gb: &edgt::model::Gearbox,
    config: &edgt::model::ModelConfig,
    op: &edgt::model::OperatingPoint,
    sys: &edgt::model::System,
) -> Vec<edgt::solve::metrics::MeshStats> {
    use edgt::model::modes;
    use edgt::solve::integrator::{Settings, Simulator};
    use edgt::solve::metrics::{Accumulator, HannWindow};
    let mut sim = Simulator::new(gb, config, Settings::default(), op).unwrap();
    let settle = 10.0 / modes::slowest_decay_rate(&modes::analyse(sys).unwrap());
    sim.advance(settle, |_| {}).unwrap();
    let window = HannWindow {
        start: settle,
        length: 200.0 / sys.meshes.last().unwrap().frequency_hz,
    };
    let mut acc = Accumulator::new(sys);
    sim.advance(window.length, |v| {
        if let Some(w) = window.weight(v.time) {
            acc.add(v.mesh_forces, w);
        }
    })
    .unwrap();
    acc.finish(sys)
}

/// The mesh index of the mirror image of mesh `j` (meshes ordered by stage, planet, kind: sun
/// then ring): reflecting the plane maps planet i of a stage of N to planet (N − i) mod N.
pub fn mirror_mesh(gb: &edgt::model::Gearbox, j: usize) -> usize {
    let (n1, n2) = (
        gb.differential.planets as usize,
        gb.encased.planets as usize,
    );
    let (offset, n, local) = if j < 2 * n1 {
        (0, n1, j)
    } else {
        (2 * n1, n2, j - 2 * n1)
    };
    let (planet, kind) = (local / 2, local % 2);
    offset + 2 * ((n - planet) % n) + kind
}
