//! The packaged FMU through an FMI 2.0 importer (`tests/importer`: the `fmi` crate): the state
//! machine, values, FMU states, threads, and its outputs against the library's own simulator.

use crate::importer;

use importer::*;

use edgt::model::dofs::THETA;
use edgt::model::{Gearbox, ModelConfig, OperatingPoint, PlanetSupport, StageId};
use edgt::solve::integrator::{Settings, Simulator, SpeedMode};
use edgt::solve::metrics::{self, Accumulator, Deviation, GROUPS};
use fmi::fmi2::binding;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::{CallbackFunctions, Fmi2Error, Fmi2Res};
use fmi::traits::{FmiImport, FmiInstance, FmiStatus};
use nalgebra::Vector2;
use std::collections::HashMap;
use std::ffi::CString;
use std::path::Path;
use std::sync::OnceLock;

const ID: &str = "EncasedDifferentialGearbox";

// ---------------------------------------------------------------------------------------------
// The library's own run of the same case, with the outputs computed from its public API.

struct Reference {
    sim: Simulator,
    acc: Accumulator,
    previous: f64,
    start: f64,
    /// Per-step extremes of every mesh force and the step-mean (input, output) speeds.
    max: Vec<f64>,
    min: Vec<f64>,
    mean_speeds: Option<[f64; 2]>,
    /// Shaft angles at the start: the FMU's angles count from there.
    origin: [f64; 2],
    /// Σ w and Σ w F_j since the statistics start: the time-mean forces behind K_γ.
    weight: f64,
    sums: Vec<f64>,
    /// Step means of the powers: input, output, the two stages' losses, every loss [W].
    powers: Option<[f64; 5]>,
}

impl Reference {
    fn new(
        gb: &Gearbox,
        config: ModelConfig,
        settings: Settings,
        speed: f64,
        stats_start: f64,
    ) -> Reference {
        let op0 = edgt::fmi2::gearbox::variables::default_operating_point(gb);
        let op = OperatingPoint {
            input_speed: speed,
            ..op0
        };
        let sim = Simulator::new(gb, &config, settings, &op).unwrap();
        let acc = Accumulator::new(sim.system());
        let forces = sim.mesh_forces().to_vec();
        let meshes = forces.len();
        let mut reference = Reference {
            sim,
            acc,
            previous: 0.0,
            start: stats_start,
            max: forces.clone(),
            min: forces,
            mean_speeds: None,
            origin: [0.0; 2],
            weight: 0.0,
            sums: vec![0.0; meshes],
            powers: None,
        };
        reference.origin = reference.angles();
        reference
    }

    /// i Φ + θ_s1 and Φ + θ_H, less the shifts of the re-assembly transfers.
    fn angles(&self) -> [f64; 2] {
        let sys = self.sim.system();
        let (l, d) = (&sys.layout, self.sim.displacement());
        let phi = self.sim.carrier_angle();
        let shift = self.sim.transfer_angles();
        [
            sys.ratios.overall * phi + d[l.sun1 + THETA] - shift[0],
            phi + d[l.carrier + THETA] - shift[1],
        ]
    }

    fn step(&mut self, h: f64) {
        let before = self.angles();
        let (acc, previous, start) = (&mut self.acc, &mut self.previous, self.start);
        let (weight, sums) = (&mut self.weight, &mut self.sums);
        let m = self.max.len();
        let (mut max, mut min) = (vec![f64::NEG_INFINITY; m], vec![f64::INFINITY; m]);
        let (mut energy, mut last) = ([0.0; 5], self.sim.time());
        self.sim
            .advance(h, |v| {
                let w = v.time - last;
                last = v.time;
                let [wi, wo] = v
                    .system
                    .shaft_speeds(v.carrier_speed, v.velocity.as_slice());
                let p = &v.losses;
                for (e, x) in energy.iter_mut().zip([
                    v.input_torque * wi,
                    v.load_torque * wo,
                    p.meshes[0] + p.planet_bearings[0],
                    p.meshes[1] + p.planet_bearings[1],
                    p.total(),
                ]) {
                    *e += w * x;
                }
                if v.time >= start {
                    let w = v.time - *previous;
                    acc.add(v.mesh_forces, w);
                    *weight += w;
                    for (s, f) in sums.iter_mut().zip(v.mesh_forces) {
                        *s += w * f;
                    }
                }
                *previous = v.time;
                for (j, f) in v.mesh_forces.iter().enumerate() {
                    max[j] = max[j].max(*f);
                    min[j] = min[j].min(*f);
                }
            })
            .unwrap();
        let after = self.angles();
        self.mean_speeds = Some([(after[0] - before[0]) / h, (after[1] - before[1]) / h]);
        self.powers = Some(energy.map(|e| e / h));
        (self.max, self.min) = (max, min);
    }

    /// The FMU's outputs by name, from the simulator state.
    fn outputs(&self, input_torque: f64) -> HashMap<String, f64> {
        let sim = &self.sim;
        let sys = sim.system();
        let (d, v) = (sim.displacement(), sim.velocity());
        let l = &sys.layout;
        let ratio = sys.ratios.overall;
        let mut o = HashMap::new();
        let input_speed = ratio * sim.carrier_speed() + v[l.sun1 + THETA];
        let output_speed = sim.carrier_speed() + v[l.carrier + THETA];
        o.insert("input_speed".into(), input_speed);
        o.insert("output_speed".into(), output_speed);
        let mean = self.mean_speeds.unwrap_or([input_speed, output_speed]);
        o.insert("input_speed_mean".into(), mean[0]);
        o.insert("output_speed_mean".into(), mean[1]);
        let (fs1, fs2) = edgt::model::kinematics::static_mesh_forces(
            sim.gearbox(),
            &sys.geometry[0],
            &sys.geometry[1],
            input_torque,
        );
        // The losses, step means (before a step: the present state's).
        let [p_in, p_out, stage1, stage2, total] = self.powers.unwrap_or_else(|| {
            let p = sim.loss_powers();
            [
                input_torque * input_speed,
                sim.load_torque() * output_speed,
                p.meshes[0] + p.planet_bearings[0],
                p.meshes[1] + p.planet_bearings[1],
                p.total(),
            ]
        });
        o.insert("power_loss_differential".into(), stage1);
        o.insert("power_loss_encased".into(), stage2);
        o.insert("power_loss_total".into(), total);
        let through = p_in.abs().max(p_out.abs());
        o.insert(
            "efficiency".into(),
            if through > 0.0 {
                (1.0 - total / through).clamp(0.0, 1.0)
            } else {
                0.0
            },
        );
        o.insert("static_mesh_force_differential".into(), fs1);
        o.insert("static_mesh_force_encased".into(), fs2);
        let angles = self.angles();
        o.insert("input_angle".into(), angles[0] - self.origin[0]);
        o.insert("output_angle".into(), angles[1] - self.origin[1]);
        let mut pins = 0.0;
        let mut friction = 0.0;
        for b in &sys.planet_bearings {
            let delta = &b.b * d;
            let rate = &b.b * v;
            let f = b.k * (Vector2::new(delta[0], delta[1]) - b.pin_error)
                + b.d * Vector2::new(rate[0], rate[1]);
            let base = format!("bearing_force_{}_{}", b.stage.as_str(), b.planet);
            o.insert(format!("{base}_radial"), f.x);
            o.insert(format!("{base}_tangential"), f.y);
            // The film that carries the instantaneous bearing force at the journal speed.
            let gb = sim.gearbox();
            let p = if b.stage == StageId::Differential {
                gb.differential.planet_bearing
            } else {
                gb.encased.planet_bearing
            };
            let jb = edgt::model::bearing::JournalBearing {
                diameter: p.diameter,
                width: p.width,
                viscosity: p.viscosity,
                clearance_ratio: p.clearance_ratio,
            };
            let omega = b.relative_speed;
            let h_min = match b.eccentricity {
                Some(_) => {
                    let eps = jb
                        .eccentricity_for_load(f.norm(), omega, gb.model.max_eccentricity)
                        .unwrap();
                    friction += jb.film(eps, omega, f.norm()).unwrap().friction_power;
                    p.clearance_ratio * p.diameter / 2.0 * (1.0 - eps)
                }
                None => 0.0,
            };
            o.insert(
                format!("bearing_min_film_{}_{}", b.stage.as_str(), b.planet),
                h_min,
            );
            if b.stage == StageId::Differential {
                pins += sys.geometry[0].centre_distance * f.y;
            }
        }
        let c = sys.coupling("f2-H");
        // Plus the losses' torque on H: the differential planets' friction reacted on it, less
        // the carrier bearing's drag (docs/model.md §20).
        let torque = pins
            + c.stiffness * (d[c.a] - d[c.b])
            + c.damping * (v[c.a] - v[c.b])
            + sys.loss_torque_on_carrier(sim.carrier_speed(), input_torque);
        o.insert("output_torque".into(), torque);
        // The carrier bearing's film at its instantaneous force K Δ + D Δ̇ (housing-fixed bush,
        // journal at the carrier speed; unloaded: the concentric film's Petroff friction).
        if sim.config().carrier_support == edgt::model::CarrierSupport::Journal {
            let c = &sim.gearbox().carrier.bearing;
            let jb = edgt::model::bearing::JournalBearing {
                diameter: c.diameter,
                width: c.width,
                viscosity: c.viscosity,
                clearance_ratio: c.clearance_ratio,
            };
            let l = sys.layout.carrier;
            let (k, damping) = sys.carrier_bearing;
            let at = |x: &[f64]| Vector2::new(x[l], x[l + 1]);
            let load = (k * at(d.as_slice()) + damping * at(v.as_slice())).norm();
            let omega = sys.speeds.carrier.abs();
            if omega > 0.0 {
                let eps = jb
                    .eccentricity_for_load(load, omega, sim.gearbox().model.max_eccentricity)
                    .unwrap();
                friction += jb.film(eps, omega, load).unwrap().friction_power;
            }
        }
        o.insert("bearing_friction_power_total".into(), friction);
        o.insert("input_power".into(), input_torque * input_speed);
        o.insert("output_power".into(), torque * output_speed);
        for (j, m) in sys.meshes.iter().enumerate() {
            o.insert(format!("mesh_force_{}", m.name), sim.mesh_forces()[j]);
            o.insert(format!("mesh_force_max_{}", m.name), self.max[j]);
            o.insert(format!("mesh_force_min_{}", m.name), self.min[j]);
            o.insert(
                format!("dte_{}", m.name),
                sim.mesh_deflections()[j] * m.flank / m.cos_base_helix,
            );
        }
        // max |x| / |mean x| over the planets, sun and ring meshes apart, the larger (with the
        // losses a planet's two meshes differ by its loss torque).
        let ratio_of = |values: &[(edgt::model::MeshKind, f64)]| {
            let mut worst = 0.0_f64;
            for kind in [
                edgt::model::MeshKind::External,
                edgt::model::MeshKind::Internal,
            ] {
                let x: Vec<f64> = values
                    .iter()
                    .filter(|(k, _)| *k == kind)
                    .map(|(_, x)| *x)
                    .collect();
                let mean = x.iter().sum::<f64>() / x.len() as f64;
                let max = x.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
                worst = worst.max(max / mean.abs());
            }
            worst
        };
        for stage in [StageId::Differential, StageId::Encased] {
            let f: Vec<_> = sys
                .meshes
                .iter()
                .zip(sim.mesh_forces())
                .filter(|(m, _)| m.stage == stage)
                .map(|(m, f)| (m.kind, *f))
                .collect();
            o.insert(
                format!("load_sharing_instantaneous_{}", stage.as_str()),
                ratio_of(&f),
            );
            // K_γ: the largest time-mean force over the mean of the stage's time-mean forces.
            let means: Vec<_> = sys
                .meshes
                .iter()
                .zip(&self.sums)
                .filter(|(m, _)| m.stage == stage)
                .map(|(m, s)| (m.kind, s / self.weight))
                .collect();
            let factor = if self.weight > 0.0 {
                ratio_of(&means)
            } else {
                0.0
            };
            o.insert(format!("load_sharing_factor_{}", stage.as_str()), factor);
        }
        if !self.acc.is_empty() {
            let stats = self.acc.finish(sys);
            for s in &stats {
                o.insert(format!("mesh_force_rms_{}", s.name), s.rms);
            }
            for (stage, kind) in GROUPS {
                o.insert(
                    format!("dynamic_deviation_{}", metrics::group_key(stage, kind)),
                    metrics::dynamic_deviation(&stats, stage, kind, Deviation::Rms),
                );
            }
        }
        o
    }
}

/// Compares FMU outputs with the reference: relative 1e-9, with the largest magnitude of the
/// same unit as floor (values that cross zero, like an elastic velocity).
fn assert_close(inst: &mut InstanceCS, expected: &HashMap<String, f64>, label: &str) {
    static UNITS: OnceLock<HashMap<String, String>> = OnceLock::new();
    let units = UNITS.get_or_init(|| {
        edgt::fmi2::gearbox::variables::table(&Gearbox::reference())
            .unwrap()
            .variables
            .into_iter()
            .map(|v| (v.name, v.unit.unwrap_or("").to_string()))
            .collect()
    });
    let mut scale: HashMap<String, f64> = HashMap::new();
    let names = output_names();
    let values = outputs(inst);
    let unit_of = |name: &str| units[name].clone();
    for (n, x) in names.iter().zip(&values) {
        if let Some(e) = expected.get(n) {
            let s = scale.entry(unit_of(n)).or_insert(0.0);
            *s = s.max(e.abs()).max(x.abs());
        }
    }
    let mut compared = 0;
    for (n, x) in names.iter().zip(&values) {
        let Some(e) = expected.get(n) else { continue };
        let floor = scale[&unit_of(n)];
        let tol = 1e-9 * e.abs().max(x.abs()).max(1e-3 * floor);
        assert!(
            (x - e).abs() <= tol,
            "{label}: {n} = {x} from the FMU, {e} from the library (difference {:e}, tolerance {tol:e})",
            x - e
        );
        compared += 1;
    }
    assert!(
        compared >= names.len() - 20,
        "{label}: only {compared} outputs compared"
    );
}

// ---------------------------------------------------------------------------------------------
// Tests.

#[test]
fn model_description_is_read_by_the_importer() {
    let md = import().model_description();
    assert_eq!(md.model_name, ID);
    assert_eq!(md.co_simulation.as_ref().unwrap().model_identifier, ID);
    assert!(
        md.guid.starts_with('{') && md.guid.len() == 38,
        "{}",
        md.guid
    );
    let names = output_names();
    for n in [
        "input_speed",
        "output_torque",
        "mesh_force_encased_internal_5",
        "dte_differential_external_1",
        "bearing_force_differential_3_tangential",
        "load_sharing_instantaneous_encased",
        "load_sharing_factor_differential",
        "mesh_force_rms_differential_internal_2",
        "dynamic_deviation_encased_external",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} missing");
    }
    let inst = new_instance("version");
    assert_eq!(Common::get_version(&inst), "2.0");
    assert_eq!(Common::get_types_platform(&inst), "default");
}

#[test]
fn start_values_and_static_start() {
    let mut inst = new_instance("start");
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    // Outputs are available in initialization mode (the static solution at the start).
    let t_d = get(&mut inst, "input_torque");
    let t_l = get(&mut inst, "load_torque");
    let gb = Gearbox::reference();
    let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
    let omega = 3000.0 * std::f64::consts::PI / 30.0;
    assert!((t_d - 1e6 / omega).abs() < 1e-9 * t_d);
    // Balanced: the input torque less the losses referred to the carrier.
    let balanced =
        edgt::model::OperatingPoint::balancing_load(&gb, &ModelConfig::of(&gb), omega, t_d);
    assert!((t_l - balanced).abs() < 1e-9 * t_l);
    assert!(t_l < 0.99 * ratio * t_d && t_l > 0.95 * ratio * t_d);
    assert!((get(&mut inst, "initial_speed") - omega).abs() < 1e-12 * omega);
    let out_torque = get(&mut inst, "output_torque");
    assert!(
        (out_torque - t_l).abs() < 1e-6 * t_l,
        "static output torque {out_torque} vs load torque {t_l}"
    );
    assert!((get(&mut inst, "input_speed") - omega).abs() < 1e-9 * omega);
    assert!((get(&mut inst, "output_speed") - omega / ratio).abs() < 1e-9 * omega);
    let p_in = get(&mut inst, "input_power");
    assert!((p_in - 1e6).abs() < 1e-6 * 1e6, "{p_in}");
    // Not exactly 1: the mesh forces at t = 0 include each mesh's transmission error.
    let sharing = get(&mut inst, "load_sharing_instantaneous_differential");
    assert!((1.0..1.5).contains(&sharing), "{sharing}");
    // K_γ has no sample before the first step.
    assert_eq!(get(&mut inst, "load_sharing_factor_differential"), 0.0);
    assert_eq!(get(&mut inst, "mesh_force_rms_encased_external_1"), 0.0);
    let mut k = [0];
    inst.get_integer(&[vr("steps_per_period")], &mut k).unwrap();
    assert_eq!(k[0], 16);
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
}

#[test]
fn illegal_call_sequences_are_refused_and_the_instance_goes_on() {
    let name = "sequence";
    let mut inst = new_instance(name);
    // DoStep before initialization.
    assert!(is_error(inst.do_step(0.0, 1e-3, true)));
    let m = last_message(name);
    assert!(
        m.contains("fmi2DoStep") && m.contains("instantiated"),
        "{m}"
    );
    // Terminate from instantiated (the Reference FMUs refuse it too).
    assert!(is_error(FmiInstance::terminate(&mut inst)));
    assert!(last_message(name).contains("fmi2Terminate"));
    // Get* before initialization.
    let mut y = [0.0];
    assert!(is_error(inst.get_real(&[vr("input_speed")], &mut y)));
    // An output cannot be set.
    assert!(is_error(set(&mut inst, "output_torque", 1.0)));
    let m = last_message(name);
    assert!(m.contains("output_torque") && m.contains("output"), "{m}");
    // The instance still works: the whole sequence follows.
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    assert!(is_error(inst.do_step(0.0, 1e-3, true)));
    assert!(last_message(name).contains("initializationMode"));
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let mut t = 0.0;
    run(&mut inst, &mut t, 1e-3, 2);
    // Second exit, setup, enter: illegal now.
    assert!(is_error(FmiInstance::exit_initialization_mode(&mut inst)));
    assert!(is_error(Common::setup_experiment(
        &mut inst, None, 0.0, None
    )));
    assert!(is_error(inst.cancel_step()));
    assert!(last_message(name).contains("fmi2CancelStep"));
    run(&mut inst, &mut t, 1e-3, 1);
    // Non-positive and non-finite step sizes.
    assert!(is_error(inst.do_step(t, 0.0, true)));
    assert!(last_message(name).contains("communicationStepSize"));
    assert!(is_error(inst.do_step(t, -1e-3, true)));
    assert!(is_error(inst.do_step(t, f64::NAN, true)));
    run(&mut inst, &mut t, 1e-3, 1);
    FmiInstance::terminate(&mut inst).unwrap();
    assert!(is_error(inst.do_step(t, 1e-3, true)));
    assert!(is_error(FmiInstance::terminate(&mut inst)));
    // Outputs stay readable after terminate.
    assert!(get(&mut inst, "input_speed") > 0.0);
    FmiInstance::reset(&mut inst).unwrap();
    assert!(is_error(FmiInstance::terminate(&mut inst)));
    init(&mut inst);
    let mut t = 0.0;
    run(&mut inst, &mut t, 1e-3, 1);
}

#[test]
fn bad_values_are_refused_with_the_variable_and_range() {
    let name = "values";
    let mut inst = new_instance(name);
    let eps0 = 0.37;
    // ε = 1.5 (schema max 1, strict 0 < ε < 1).
    assert!(is_error(set(&mut inst, "differential_eccentricity", 1.5)));
    let m = last_message(name);
    assert!(
        m.contains("differential_eccentricity")
            && m.contains("0.001 <= value <= 0.999")
            && m.contains("1.5"),
        "{m}"
    );
    // The boundary itself is outside (exclusive).
    assert!(is_error(set(&mut inst, "encased_eccentricity", 1.0)));
    assert!(is_error(set(&mut inst, "encased_eccentricity", 0.0)));
    assert!(is_error(set(&mut inst, "differential_viscosity", -0.01)));
    assert!(last_message(name).contains("differential_viscosity"));
    assert!(is_error(set(
        &mut inst,
        "differential_clearance_ratio",
        0.5
    )));
    assert!(is_error(set(&mut inst, "rho_inf", 1.5)));
    assert!(is_error(set(&mut inst, "initial_speed", f64::NAN)));
    assert!(is_error(set(&mut inst, "input_inertia", -1.0)));
    assert!(last_message(name).contains("input_inertia"));
    assert!(is_error(set(&mut inst, "input_torque", f64::NAN)));
    let m = last_message(name);
    assert!(
        m.contains("input_torque") && m.contains("<= value <= 1e9"),
        "{m}"
    );
    assert!(is_error(set(&mut inst, "input_torque", 2e9)));
    assert!(is_error(set(&mut inst, "load_torque", f64::INFINITY)));
    // Unknown value reference, wrong type.
    assert!(is_error(inst.set_real(&[99_999], &[1.0])));
    assert!(last_message(name).contains("unknown value reference 99999"));
    assert!(is_error(set(&mut inst, "steps_per_period", 8.0)));
    assert!(last_message(name).contains("Integer"));
    assert!(is_error(inst.set_integer(&[vr("steps_per_period")], &[1])));
    assert!(last_message(name).contains("steps_per_period"));
    assert!(is_error(inst.set_integer(&[vr("speed_mode")], &[2])));
    // A batch with one bad value applies nothing.
    assert!(is_error(inst.set_real(
        &[vr("differential_eccentricity"), vr("encased_eccentricity")],
        &[0.5, 2.0]
    )));
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    assert_eq!(get(&mut inst, "differential_eccentricity"), eps0);
    // A good value is applied in initialization mode.
    set(&mut inst, "differential_eccentricity", 0.4).unwrap();
    assert_eq!(get(&mut inst, "differential_eccentricity"), 0.4);
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let mut t = 0.0;
    run(&mut inst, &mut t, 1e-3, 3);
    let before = outputs(&mut inst);
    // Fixed parameter after initialization.
    assert!(is_error(set(&mut inst, "differential_eccentricity", 0.5)));
    let m = last_message(name);
    assert!(
        m.contains("differential_eccentricity") && m.contains("fixed parameter"),
        "{m}"
    );
    assert!(is_error(
        inst.set_integer(&[vr("planet_bearing_model")], &[1])
    ));
    // NaN torque while running; nothing computed is lost.
    assert!(is_error(set(&mut inst, "input_torque", f64::NAN)));
    assert!(is_error(set(
        &mut inst,
        "mesh_force_differential_external_1",
        0.0
    )));
    assert_eq!(bits(&outputs(&mut inst)), bits(&before));
    assert_eq!(get(&mut inst, "differential_eccentricity"), 0.4);
    // The tunable parameter and the inputs can be set.
    set(&mut inst, "statistics_start_time", 0.0).unwrap();
    let t_l = get(&mut inst, "load_torque");
    set(&mut inst, "load_torque", t_l * 1.01).unwrap();
    run(&mut inst, &mut t, 1e-3, 2);
    assert!(get(&mut inst, "mesh_force_rms_differential_external_1") > 0.0);
}

#[test]
fn outputs_equal_the_library_simulator() {
    let gb = Gearbox::reference();
    let h = 1e-3;
    let stats_start = 2.5e-3;
    let mut inst = new_instance("compare");
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    set(&mut inst, "statistics_start_time", stats_start).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let speed = get(&mut inst, "initial_speed");
    let mut lib = Reference::new(
        &gb,
        ModelConfig::of(&gb),
        Settings::default(),
        speed,
        stats_start,
    );
    let t_d = get(&mut inst, "input_torque");
    assert_close(&mut inst, &lib.outputs(t_d), "t = 0");
    let mut t = 0.0;
    for k in 0..8 {
        inst.do_step(t, h, true).unwrap();
        lib.step(h);
        t += h;
        assert_close(&mut inst, &lib.outputs(t_d), &format!("step {k}"));
    }
    // Variable step sizes and a torque change (through set_torques, as the FMU does).
    let (t_d2, t_l2) = (t_d * 1.2, get(&mut inst, "load_torque") * 0.9);
    set(&mut inst, "input_torque", t_d2).unwrap();
    set(&mut inst, "load_torque", t_l2).unwrap();
    lib.sim.set_torques(t_d2, t_l2).unwrap();
    for (k, h) in [2.5e-4, 3e-3, 7e-4].into_iter().enumerate() {
        inst.do_step(t, h, true).unwrap();
        lib.step(h);
        t += h;
        let mut e = lib.outputs(t_d2);
        // The FMU's deviation follows the current torque; the library's Accumulator keeps the
        // static force of its start, so compare the statistics only at constant torque.
        e.retain(|k, _| !k.starts_with("dynamic_deviation"));
        assert_close(&mut inst, &e, &format!("after the torque change, step {k}"));
    }
    let last = inst.last_successful_time().unwrap();
    assert!((last - t).abs() < 1e-12);
}

/// Pin-position errors as FMU parameters: the running K_γ of the time-mean forces equals the
/// library's static K_γ of the same error (the mean of a steady response is its static
/// solution; expected value from `statics::solve`, not from the FMU), and 1 without an error
/// (an ideal train shares equally, ISO 6336-1 §8 / AGMA 6123 K_γ = 1). The instantaneous
/// ratio, which carries the mesh dynamics, stays above 1 either way.
#[test]
fn pin_errors_as_parameters_give_the_running_load_sharing_factor() {
    use edgt::model::{assemble, statics};
    let run = |error: f64| {
        let mut inst = new_instance(&format!("pins{error}"));
        FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
        set(&mut inst, "pin_tangential_error_encased_1", error).unwrap();
        FmiInstance::exit_initialization_mode(&mut inst).unwrap();
        assert_eq!(get(&mut inst, "pin_tangential_error_encased_1"), error);
        let mut t = 0.0;
        for _ in 0..40 {
            inst.do_step(t, 1e-3, true).unwrap();
            t += 1e-3;
        }
        (
            get(&mut inst, "load_sharing_factor_encased"),
            get(&mut inst, "load_sharing_factor_differential"),
            get(&mut inst, "load_sharing_instantaneous_encased"),
        )
    };
    let gb = Gearbox::from_toml_str(
        edgt::model::params::REFERENCE_TOML,
        &["encased.pin_tangential_errors=[2e-5, 0, 0, 0, 0]".into()],
    )
    .unwrap();
    let op = edgt::fmi2::gearbox::variables::default_operating_point(&gb);
    let sys = assemble(&gb, &ModelConfig::of(&gb), &op).unwrap();
    let expected = statics::solve(&sys).unwrap().load_sharing[1];
    assert!(expected > 1.05, "{expected}");
    let (k_encased, k_differential, instantaneous) = run(2e-5);
    assert!(
        (k_encased / expected - 1.0).abs() < 2e-3,
        "FMU K_gamma {k_encased}, static {expected}"
    );
    assert!(k_differential < k_encased, "{k_differential}");
    assert!(instantaneous > 1.0);
    let (k0, _, instantaneous0) = run(0.0);
    assert!((k0 - 1.0).abs() < 2e-3, "{k0}");
    assert!(instantaneous0 > k0);
    // No load, no sharing: unloaded steps do not enter K_γ (0, not a ratio of near-zero means).
    let mut idle = new_instance("pins-idle");
    FmiInstance::enter_initialization_mode(&mut idle, None, 0.0, None).unwrap();
    set(&mut idle, "input_torque", 0.0).unwrap();
    set(&mut idle, "load_torque", 0.0).unwrap();
    FmiInstance::exit_initialization_mode(&mut idle).unwrap();
    let mut t = 0.0;
    for _ in 0..10 {
        idle.do_step(t, 1e-3, true).unwrap();
        t += 1e-3;
    }
    assert_eq!(get(&mut idle, "load_sharing_factor_encased"), 0.0);
    assert_eq!(get(&mut idle, "load_sharing_factor_differential"), 0.0);
    // Out of range: refused with the name and the range.
    let mut inst = new_instance("pins-range");
    let e = set(&mut inst, "pin_tangential_error_encased_2", 0.01).unwrap_err();
    let _ = e;
    let m = last_message("pins-range");
    assert!(
        m.contains("pin_tangential_error_encased_2") && m.contains("0.001"),
        "{m}"
    );
}

#[test]
fn spring_bearings_and_free_speed_equal_the_library() {
    let gb = Gearbox::reference();
    let mut inst = new_instance("free");
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    inst.set_integer(&[vr("planet_bearing_model"), vr("speed_mode")], &[1, 1])
        .unwrap();
    let mut k = [0, 0];
    inst.get_integer(&[vr("planet_bearing_model"), vr("speed_mode")], &mut k)
        .unwrap();
    assert_eq!(k, [1, 1]);
    set(&mut inst, "initial_speed", 200.0).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let t_d = get(&mut inst, "input_torque");
    let config = ModelConfig {
        planet_support: PlanetSupport::Spring,
        ..ModelConfig::of(&gb)
    };
    let settings = Settings {
        speed_mode: SpeedMode::Free,
        ..Settings::default()
    };
    let mut lib = Reference::new(&gb, config, settings, 200.0, 0.0);
    // Unbalanced: the train accelerates.
    let t_l = get(&mut inst, "load_torque") * 0.5;
    set(&mut inst, "load_torque", t_l).unwrap();
    lib.sim.set_torques(t_d, t_l).unwrap();
    let mut t = 0.0;
    for k in 0..6 {
        inst.do_step(t, 2e-3, true).unwrap();
        lib.step(2e-3);
        t += 2e-3;
        let mut e = lib.outputs(t_d);
        e.retain(|k, _| !k.starts_with("dynamic_deviation"));
        assert_close(&mut inst, &e, &format!("free, step {k}"));
    }
    assert!(get(&mut inst, "input_speed") > 200.0 * 1.001);
}

/// FMI 2.0 §4.2.2: currentCommunicationPoint is the FMU's time. A skipped or repeated step is
/// refused (fmi2Error, nothing changes), the round-off of a master that adds up its steps is
/// accepted silently; a step beyond stopTime is refused.
#[test]
fn communication_point_mismatch_is_refused() {
    let name = "mismatch";
    let mut inst = new_instance(name);
    init(&mut inst);
    inst.do_step(0.0, 1e-3, true).unwrap();
    assert!(is_error(inst.do_step(0.5, 1e-3, true)));
    assert!(last_message(name).contains("currentCommunicationPoint = 0.5"));
    assert!(is_error(inst.do_step(0.0, 1e-3, true)));
    inst.do_step(1e-3, 1e-3, true).unwrap();
    let last = inst.last_successful_time().unwrap();
    assert!((last - 0.002).abs() < 1e-15, "{last}");
    // A tiny float drift is accepted silently.
    let n = messages(name).len();
    inst.do_step(0.002 + 1e-15, 1e-3, true).unwrap();
    assert_eq!(messages(name).len(), n);
    // Stop time.
    let mut bounded = new_instance("stop-time");
    FmiInstance::enter_initialization_mode(&mut bounded, None, 0.0, Some(0.002)).unwrap();
    FmiInstance::exit_initialization_mode(&mut bounded).unwrap();
    bounded.do_step(0.0, 1e-3, true).unwrap();
    bounded.do_step(1e-3, 1e-3, true).unwrap();
    assert!(is_error(bounded.do_step(2e-3, 1e-3, true)));
    assert!(last_message("stop-time").contains("stopTime = 0.002"));
    // A start time other than 0 (fmi2SetupExperiment).
    let mut late = new_instance("late-start");
    FmiInstance::enter_initialization_mode(&mut late, None, 10.0, Some(11.0)).unwrap();
    FmiInstance::exit_initialization_mode(&mut late).unwrap();
    assert!(matches!(late.do_step(10.0, 1e-3, true), Ok(Fmi2Res::OK)));
    assert!((late.last_successful_time().unwrap() - 10.001).abs() < 1e-12);
}

/// The standard scenario for the bit-identity tests: 6 steps, a torque change, 4 more.
fn scenario(inst: &mut InstanceCS) -> Vec<f64> {
    init(inst);
    let mut t = 0.0;
    run(inst, &mut t, 1e-3, 6);
    let t_l = get(inst, "load_torque");
    set(inst, "load_torque", 0.97 * t_l).unwrap();
    run(inst, &mut t, 1e-3, 4);
    outputs(inst)
}

#[test]
fn fmu_state_round_trip_continues_bit_identically() {
    let mut inst = new_instance("state");
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    // A speed for which (ω/i)·i ≠ ω in floating point: the live run and a restored one must
    // still be assembled at the same operating point.
    set(&mut inst, "initial_speed", 227.67261723707225).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let mut t = 0.0;
    run(&mut inst, &mut t, 1e-3, 5);
    let saved = inst.get_fmu_state().unwrap();
    let t_saved = t;
    run(&mut inst, &mut t, 1e-3, 3);
    set(&mut inst, "input_torque", 2000.0).unwrap();
    run(&mut inst, &mut t, 5e-4, 2);
    let a = outputs(&mut inst);
    // Back to the saved state: the same calls give the same bits.
    assert!(inst.set_fmu_state(&saved).ok().is_ok());
    let mut t = t_saved;
    assert!((get(&mut inst, "input_torque") - 2000.0).abs() > 1.0);
    run(&mut inst, &mut t, 1e-3, 3);
    set(&mut inst, "input_torque", 2000.0).unwrap();
    run(&mut inst, &mut t, 5e-4, 2);
    assert_eq!(bits(&outputs(&mut inst)), bits(&a));
    // Serialized, read by another instance.
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let mut other = new_instance("state-other");
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    assert!(other.set_fmu_state(&restored).ok().is_ok());
    let mut t = t_saved;
    run(&mut other, &mut t, 1e-3, 3);
    set(&mut other, "input_torque", 2000.0).unwrap();
    run(&mut other, &mut t, 5e-4, 2);
    assert_eq!(bits(&outputs(&mut other)), bits(&a));
    // The same bytes again (deterministic serialization), and an updated state in place.
    assert_eq!(other.serialize_fmu_state(&restored).unwrap(), bytes);
    assert!(other.update_fmu_state(&restored).ok().is_ok());
    assert_ne!(other.serialize_fmu_state(&restored).unwrap(), bytes);
    // A state saved before initialization cannot be set after it (the instance would be left
    // without a simulation): refused, the instance goes on.
    let mut fresh = new_instance("state-fresh");
    let early = fresh.get_fmu_state().unwrap();
    init(&mut fresh);
    assert!(is_error(fresh.set_fmu_state(&early).ok()));
    assert!(last_message("state-fresh").contains("cannot be restored after it"));
    fresh.do_step(0.0, 1e-3, true).unwrap();
}

#[test]
fn corrupted_or_foreign_serialized_states_are_refused() {
    let name = "corrupt";
    let mut inst = new_instance(name);
    init(&mut inst);
    let mut t = 0.0;
    run(&mut inst, &mut t, 1e-3, 2);
    let st = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&st).unwrap();
    let mut flipped = bytes.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x10;
    assert!(is_error(inst.deserialize_fmu_state(&flipped)));
    assert!(
        last_message(name).contains("checksum"),
        "{}",
        last_message(name)
    );
    assert!(is_error(
        inst.deserialize_fmu_state(&bytes[..bytes.len() - 1])
    ));
    assert!(is_error(inst.deserialize_fmu_state(&bytes[..10])));
    let mut wrong_magic = bytes.clone();
    wrong_magic[0] = b'X';
    assert!(is_error(inst.deserialize_fmu_state(&wrong_magic)));
    assert!(is_error(inst.deserialize_fmu_state(&[])));
    // Still usable.
    run(&mut inst, &mut t, 1e-3, 1);

    // A state of another gearbox (another GUID) is refused.
    let other_toml =
        edgt::model::params::REFERENCE_TOML.replacen("viscosity = 0.04", "viscosity = 0.05", 1);
    assert_ne!(other_toml, edgt::model::params::REFERENCE_TOML);
    let other_fmu = package("other-viscosity", &other_toml);
    let other_import: Fmi2Import = fmi::import::from_path(&other_fmu).unwrap();
    assert_ne!(
        other_import.model_description().guid,
        import().model_description().guid
    );
    let mut foreign = other_import.instantiate_cs("foreign", false, true).unwrap();
    init(&mut foreign);
    let fst = foreign.get_fmu_state().unwrap();
    let foreign_bytes = foreign.serialize_fmu_state(&fst).unwrap();
    assert!(is_error(inst.deserialize_fmu_state(&foreign_bytes)));
    let m = last_message(name);
    assert!(m.contains("another model"), "{m}");
    run(&mut inst, &mut t, 1e-3, 1);
}

#[test]
fn two_instances_and_two_threads_give_the_same_results_as_one() {
    let alone = scenario(&mut new_instance("alone"));
    // Two instances interleaved in one thread.
    let mut a = new_instance("pair-a");
    let mut b = new_instance("pair-b");
    init(&mut a);
    init(&mut b);
    let mut t = 0.0;
    for k in 0..10 {
        if k == 6 {
            for i in [&mut a, &mut b] {
                let t_l = get(i, "load_torque");
                set(i, "load_torque", 0.97 * t_l).unwrap();
            }
        }
        a.do_step(t, 1e-3, true).unwrap();
        b.do_step(t, 1e-3, true).unwrap();
        t += 1e-3;
    }
    assert_eq!(bits(&outputs(&mut a)), bits(&alone));
    assert_eq!(bits(&outputs(&mut b)), bits(&alone));
    // Two threads, one instance each, same library.
    let results: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|k| s.spawn(move || scenario(&mut new_instance(&format!("thread-{k}")))))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for r in results {
        assert_eq!(bits(&r), bits(&alone));
    }
}

#[test]
fn reset_restores_start_values_and_time() {
    let mut inst = new_instance("reset");
    let first = scenario(&mut inst);
    FmiInstance::terminate(&mut inst).unwrap();
    FmiInstance::reset(&mut inst).unwrap();
    // Start values are back (the scenario changed load_torque).
    let mut fresh = new_instance("reset-fresh");
    FmiInstance::enter_initialization_mode(&mut fresh, None, 0.0, None).unwrap();
    let start_load = get(&mut fresh, "load_torque");
    // Reset from stepComplete too.
    assert_eq!(bits(&scenario(&mut inst)), bits(&first));
    FmiInstance::reset(&mut inst).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    assert_eq!(get(&mut inst, "load_torque"), start_load);
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    assert_eq!(inst.last_successful_time().unwrap(), 0.0);
    inst.do_step(0.0, 1e-3, true).unwrap();
}

#[test]
fn divergence_returns_discard_with_the_last_successful_time() {
    let name = "diverge";
    let mut inst = new_instance(name);
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    for stage in ["differential", "encased"] {
        set(&mut inst, &format!("{stage}_eccentricity"), 0.01).unwrap();
        set(&mut inst, &format!("{stage}_clearance_ratio"), 0.02).unwrap();
    }
    set(
        &mut inst,
        "initial_speed",
        9000.0 * std::f64::consts::PI / 30.0,
    )
    .unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let h = 0.02;
    let mut t = 0.0;
    let saved = inst.get_fmu_state().unwrap();
    let failed_at = loop {
        match inst.do_step(t, h, true) {
            Ok(_) => t += h,
            Err(Fmi2Error::Discard) => break t,
            Err(e) => panic!("unexpected {e:?}"),
        }
        assert!(t < 1.0, "no divergence by 1 s");
    };
    let m = last_message(name);
    assert!(m.contains("diverged"), "{m}");
    let last = inst.last_successful_time().unwrap();
    assert!(
        last >= failed_at && last < failed_at + h,
        "{last} vs {failed_at}"
    );
    assert!(inst.terminated().unwrap());
    let y = outputs(&mut inst);
    assert!(y.iter().all(|v| v.is_finite()));
    // Stepping on from stepFailed is illegal; the state can be rolled back.
    assert!(is_error(inst.do_step(t, h, true)));
    assert!(inst.set_fmu_state(&saved).ok().is_ok());
    // The FMU state carries the instance's clock: back to the time it was taken at.
    assert_eq!(inst.last_successful_time().unwrap(), 0.0);
    inst.do_step(0.0, h, true).unwrap();
    assert!((inst.last_successful_time().unwrap() - h).abs() < 1e-15);
    FmiInstance::terminate(&mut inst).unwrap();
    // fmi2Reset: start values and start time, as freshly instantiated — the same run as a new
    // instance's, bit for bit.
    FmiInstance::reset(&mut inst).unwrap();
    init(&mut inst);
    assert_eq!(inst.last_successful_time().unwrap(), 0.0);
    let mut fresh = new_instance("diverge-fresh");
    init(&mut fresh);
    assert_eq!(
        get(&mut inst, "differential_eccentricity"),
        get(&mut fresh, "differential_eccentricity")
    );
    inst.do_step(0.0, 1e-3, true).unwrap();
    fresh.do_step(0.0, 1e-3, true).unwrap();
    let (a, b) = (outputs(&mut inst), outputs(&mut fresh));
    assert!(
        a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()),
        "a reset instance steps as a new one"
    );
}

#[test]
fn unsupported_functions_and_status_queries() {
    let name = "status";
    let mut inst = new_instance(name);
    init(&mut inst);
    inst.do_step(0.0, 1e-3, true).unwrap();
    assert!(!inst.terminated().unwrap());
    assert!((inst.last_successful_time().unwrap() - 1e-3).abs() < 1e-15);
    // FMI 2.0 §4.2.3: a status the slave cannot provide is answered with fmi2Discard, and the
    // instance stays in stepComplete (the next step still works).
    assert!(matches!(inst.do_step_status(), Err(Fmi2Error::Discard)));
    assert!(last_message(name).contains("fmi2Pending"));
    assert!(matches!(
        inst.pending_status(),
        Err(Fmi2Error::Discard) | Ok(_)
    ));
    let mut dv = [0.0];
    assert!(is_error(Common::get_directional_derivative(
        &inst,
        &[vr("output_torque")],
        &[vr("input_torque")],
        &[1.0],
        &mut dv
    )));
    assert!(last_message(name).contains("not supported"));
    // Boolean and String variables do not exist.
    let mut b = [0];
    assert!(is_error(inst.get_boolean(&[vr("input_speed")], &mut b)));
    assert!(last_message(name).contains("Boolean"));
    inst.get_boolean(&[], &mut []).unwrap();
    inst.do_step(1e-3, 1e-3, true).unwrap();
}

/// Raw C calls through the importer's binding, for what the high-level API cannot express.
mod raw {
    use super::*;

    pub fn binding() -> binding::Fmi2Binding {
        import().binding(ID).unwrap()
    }

    pub fn resources() -> String {
        import().canonical_resource_path_string()
    }

    pub fn guid() -> CString {
        CString::new(import().model_description().guid.clone()).unwrap()
    }

    pub fn instantiate(
        b: &binding::Fmi2Binding,
        name: &str,
        kind: binding::fmi2Type,
        guid: &CString,
        resources: Option<&str>,
        callbacks: Option<&CallbackFunctions>,
    ) -> binding::fmi2Component {
        let name = CString::new(name).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        unsafe {
            b.fmi2Instantiate(
                name.as_ptr(),
                kind,
                guid.as_ptr(),
                res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                callbacks.map_or(std::ptr::null(), |c| {
                    c as *const CallbackFunctions as *const _
                }),
                0,
                1,
            )
        }
    }
}

#[test]
fn instantiate_refuses_what_does_not_fit() {
    init_log();
    let b = raw::binding();
    let cb = CallbackFunctions::default();
    let guid = raw::guid();
    let res = raw::resources();
    let cs = binding::fmi2Type_fmi2CoSimulation;
    // A good one first.
    let c = raw::instantiate(&b, "raw-ok", cs, &guid, Some(&res), Some(&cb));
    assert!(!c.is_null());
    unsafe { b.fmi2FreeInstance(c) };
    // Model Exchange.
    let c = raw::instantiate(
        &b,
        "raw-me",
        binding::fmi2Type_fmi2ModelExchange,
        &guid,
        Some(&res),
        Some(&cb),
    );
    assert!(c.is_null());
    assert!(last_message("raw-me").contains("Co-Simulation"));
    // NULL functions, NULL logger.
    assert!(raw::instantiate(&b, "raw-nofn", cs, &guid, Some(&res), None).is_null());
    let no_logger = CallbackFunctions {
        logger: None,
        ..CallbackFunctions::default()
    };
    assert!(raw::instantiate(&b, "raw-nolog", cs, &guid, Some(&res), Some(&no_logger)).is_null());
    // Wrong GUID.
    let wrong = CString::new("{00000000-0000-8000-8000-000000000000}").unwrap();
    assert!(raw::instantiate(&b, "raw-guid", cs, &wrong, Some(&res), Some(&cb)).is_null());
    assert!(last_message("raw-guid").contains("does not match"));
    // Bad resource locations.
    for (tag, loc) in [
        ("raw-http", "http://example.invalid/resources"),
        ("raw-rel", "file:relative/resources"),
        ("raw-host", "file://otherhost/tmp/resources"),
        ("raw-pct", "file:///tmp/%zz"),
        ("raw-missing", "file:///nonexistent/edgt/resources"),
    ] {
        assert!(
            raw::instantiate(&b, tag, cs, &guid, Some(loc), Some(&cb)).is_null(),
            "{loc}"
        );
        assert!(last_message(tag).contains("fmi2Instantiate"), "{tag}");
    }
    assert!(raw::instantiate(&b, "raw-null", cs, &guid, None, Some(&cb)).is_null());
    // file:/abs and percent-encoded paths (a space and braces, as in some masters' temp dirs).
    let path = res.strip_prefix("file://").unwrap();
    let odd = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmu_importer/odd dir {x}/resources");
    std::fs::create_dir_all(&odd).unwrap();
    std::fs::copy(
        Path::new(&percent_decode(path)).join("gearbox.toml"),
        odd.join("gearbox.toml"),
    )
    .unwrap();
    let encoded = odd
        .to_str()
        .unwrap()
        .replace(' ', "%20")
        .replace('{', "%7B")
        .replace('}', "%7D");
    for loc in [
        format!("file:{path}"),
        format!("file://{encoded}"),
        format!("file:{encoded}/"),
    ] {
        let c = raw::instantiate(&b, "raw-forms", cs, &guid, Some(&loc), Some(&cb));
        assert!(!c.is_null(), "{loc}: {}", last_message("raw-forms"));
        unsafe { b.fmi2FreeInstance(c) };
    }
}

fn percent_decode(s: &str) -> String {
    let mut out = Vec::new();
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            out.push(u8::from_str_radix(&s[i + 1..i + 3], 16).unwrap());
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).unwrap()
}

#[test]
fn a_stale_model_description_is_caught_at_instantiation() {
    init_log();
    // XML of the reference gearbox with the binary and resources of another one.
    let other_toml = edgt::model::params::REFERENCE_TOML.replacen(
        "mesh_damping_ratio = 0.07",
        "mesh_damping_ratio = 0.08",
        1,
    );
    let other = package("other-damping", &other_toml);
    let hybrid = Path::new(env!("CARGO_TARGET_TMPDIR")).join("fmu_tests/hybrid.fmu");
    {
        let mut src = zip::ZipArchive::new(std::fs::File::open(&other).unwrap()).unwrap();
        let mut reference =
            zip::ZipArchive::new(std::fs::File::open(reference_fmu()).unwrap()).unwrap();
        let mut out = zip::ZipWriter::new(std::fs::File::create(&hybrid).unwrap());
        for i in 0..src.len() {
            let name = src.by_index(i).unwrap().name().to_string();
            let mut data = Vec::new();
            if name == "modelDescription.xml" {
                std::io::Read::read_to_end(&mut reference.by_name(&name).unwrap(), &mut data)
                    .unwrap();
            } else {
                std::io::Read::read_to_end(&mut src.by_index(i).unwrap(), &mut data).unwrap();
            }
            out.start_file(name.as_str(), zip::write::SimpleFileOptions::default())
                .unwrap();
            std::io::Write::write_all(&mut out, &data).unwrap();
        }
        out.finish().unwrap();
    }
    let imp: Fmi2Import = fmi::import::from_path(&hybrid).unwrap();
    assert!(imp.instantiate_cs("stale", false, true).is_err());
    assert!(last_message("stale").contains("does not match"));
}

#[test]
fn debug_logging_categories() {
    let name = "logging";
    let mut inst = new_instance(name);
    Common::set_debug_logging(&mut inst, true, &["logCalls"]).unwrap();
    init(&mut inst);
    inst.do_step(0.0, 1e-3, true).unwrap();
    assert!(messages(name).iter().any(|m| m.starts_with("fmi2DoStep(")));
    assert!(is_error(Common::set_debug_logging(
        &mut inst,
        true,
        &["logNothing"]
    )));
    assert!(last_message(name).contains("logNothing"));
    // Everything off: call traces stop, but errors are always reported (as the LogCategories
    // descriptions say, and as the Reference FMUs do).
    Common::set_debug_logging(&mut inst, false, &[]).unwrap();
    let n = messages(name).len();
    inst.do_step(1e-3, 1e-3, true).unwrap();
    assert_eq!(messages(name).len(), n);
    assert!(is_error(FmiInstance::exit_initialization_mode(&mut inst)));
    assert_eq!(messages(name).len(), n + 1);
    assert!(last_message(name).contains("illegal call sequence"));
}
