//! The losses acting on the power flow (docs/model.md §20): each loss against its closed form
//! or its source's exponents, the torque balance it enters, and the power and energy balances
//! of steady running, a run-up and a crash stop in both mesh models.

use edgt::model::losses::{LossSource, mesh_loss_factors};
use edgt::model::{Gearbox, MeshKind, ModelConfig, OperatingPoint, StageId, assemble, statics};
use edgt::solve::cosim::{PowerSums, Stepper};
use edgt::solve::integrator::{MeshModel, Settings, Simulator, SpeedMode};
use std::f64::consts::PI;

fn lossy() -> ModelConfig {
    ModelConfig {
        losses: true,
        ..ModelConfig::default()
    }
}

/// The rated point, its load balancing the input torque less the losses.
fn rated(gb: &Gearbox, config: &ModelConfig) -> OperatingPoint {
    let r = gb.rating();
    OperatingPoint::balanced(gb, config, r.input_speed_rpm, r.power)
}

/// Closed form: an unloaded journal (ε → 0) shears the full clearance, T = 2π μ ω R³ L / c
/// (Petroff 1883), the limit of the short-bearing friction the carrier bearing uses.
#[test]
fn the_unloaded_carrier_bearing_has_petroffs_friction() {
    let gb = Gearbox::reference();
    let sys = assemble(&gb, &lossy(), &rated(&gb, &lossy())).unwrap();
    let losses = sys.losses.as_ref().unwrap();
    let carrier = losses
        .elements
        .iter()
        .find(|e| e.source == LossSource::CarrierBearing)
        .unwrap();
    let b = &gb.carrier.bearing;
    let r = 0.5 * b.diameter;
    let petroff = 2.0 * PI * b.viscosity * r.powi(3) * b.width / (b.clearance_ratio * r);
    assert!((carrier.viscous - petroff).abs() < 1e-9 * petroff);
    assert_eq!(carrier.constant, 0.0);
    assert_eq!(carrier.ratio, 1.0);
}

/// The element forces and the carrier-referred torque the speed update uses are two code paths:
/// rᵀ f_loss = −T_loss (the loss power is T_loss·Ω), at speeds ahead, near zero and astern.
#[test]
fn the_loss_forces_do_the_work_of_the_carrier_torque() {
    let gb = Gearbox::reference();
    let sys = assemble(&gb, &lossy(), &rated(&gb, &lossy())).unwrap();
    let l = sys.losses.as_ref().unwrap();
    let td = sys.operating_point.input_torque;
    for omega in [sys.speeds.carrier, 1e-4, -0.3 * sys.speeds.carrier] {
        let work = sys.rigid_body.dot(&l.force(sys.dof(), omega, td));
        let torque = l.carrier_torque(omega, td);
        assert!(
            (work + torque).abs() < 1e-12 * torque.abs().max(1.0),
            "{work} vs {torque}"
        );
        assert!(torque * omega >= 0.0);
        let p = l.powers(omega, td).total();
        assert!((p - torque * omega).abs() < 1e-12 * p.abs().max(1e-9));
    }
}

/// μ_mz·H_V of the encased stage's sun–planet and ring–planet meshes at rated, by hand from the
/// gear data (ISO/TR 14179-2 as in Höhn, Michaelis & Hinterstoißer 2009: Ohlendorf's H_V with
/// the addendum contact ratios, Schlenk's μ_mz in N/mm, m/s, mm, mPa·s, µm; no profile shift,
/// so the working pressure angle is α_t and the working pitch radii the pitch radii).
#[test]
fn mesh_friction_is_the_hand_calculation() {
    let gb = Gearbox::reference();
    let e = &gb.encased;
    let op = rated(&gb, &lossy());
    let sys = assemble(&gb, &lossy(), &op).unwrap();
    let (zs, zp, zr) = (
        f64::from(e.sun_teeth),
        f64::from(e.planet_teeth),
        f64::from(e.ring_teeth),
    );
    let mn = e.normal_module;
    let alpha_n = e.normal_pressure_angle_deg.to_radians();
    let beta = e.helix_angle_deg.to_radians();
    let alpha_t = (alpha_n.tan() / beta.cos()).atan();
    let beta_b = (beta.tan() * alpha_t.cos()).atan();
    let mt = mn / beta.cos();
    let pitch = |z: f64| 0.5 * mt * z;
    let base = |z: f64| pitch(z) * alpha_t.cos();
    let p_bt = PI * mt * alpha_t.cos();
    let tip = |z: f64| (pitch(z) + mn).powi(2) - base(z).powi(2);
    let ring_tip = (pitch(zr) - mn).powi(2) - base(zr).powi(2);
    let eps_planet = (tip(zp).sqrt() - base(zp) * alpha_t.tan()) / p_bt;
    let eps_sun_mesh =
        (tip(zs).sqrt() + tip(zp).sqrt() - (pitch(zs) + pitch(zp)) * alpha_t.sin()) / p_bt;
    let eps_ring_mesh =
        (tip(zp).sqrt() - ring_tip.sqrt() + (pitch(zr) - pitch(zp)) * alpha_t.sin()) / p_bt;
    let h_v = |eps: f64, other: f64| {
        PI * (1.0 / zp + other) / beta_b.cos()
            * (1.0 - eps + eps_planet.powi(2) + (eps - eps_planet).powi(2))
    };
    let spin = edgt::model::kinematics::speeds(&gb, op.input_speed)
        .star_planet
        .abs();
    let force = sys.static_mesh_force[1].abs();
    let load = force / (2.0 * e.face_width_per_helix * 1e3);
    let v_sum = 2.0 * spin * pitch(zp) * alpha_t.sin();
    let rho = |z: f64| 1e3 * pitch(z) * alpha_t.sin() / beta_b.cos();
    let mu = |rho_red: f64| {
        0.048 * (load / (v_sum * rho_red)).powf(0.2) * 40f64.powf(-0.05) * 0.5f64.powf(0.25)
    };
    let sun = mu(rho(zp) * rho(zs) / (rho(zs) + rho(zp))) * h_v(eps_sun_mesh, 1.0 / zs);
    let ring = mu(rho(zp) * rho(zr) / (rho(zr) - rho(zp))) * h_v(eps_ring_mesh, -1.0 / zr);
    let f = mesh_loss_factors(
        &gb,
        &sys.geometry,
        StageId::Encased,
        op.input_speed,
        op.input_torque,
    );
    assert!(
        (f.sun_planet / sun - 1.0).abs() < 1e-12,
        "{} vs {sun}",
        f.sun_planet
    );
    assert!(
        (f.ring_planet / ring - 1.0).abs() < 1e-12,
        "{} vs {ring}",
        f.ring_planet
    );
}

/// Schlenk's coefficient of friction (ISO/TR 14179-2; Höhn, Michaelis & Hinterstoißer 2009):
/// μ_mz ∝ (F_bt/b)^0.2 (v_ΣC)^−0.2 η^−0.05 Ra^0.25 X_L, and Ohlendorf's H_V depends on the
/// geometry only, so μ_mz·H_V scales with these exponents exactly.
#[test]
fn mesh_friction_follows_schlenks_exponents() {
    let gb = Gearbox::reference();
    let sys = assemble(&gb, &lossy(), &rated(&gb, &lossy())).unwrap();
    let w = sys.operating_point.input_speed;
    let t = sys.operating_point.input_torque;
    let at = |gb: &Gearbox, w: f64, t: f64| {
        StageId::ALL.map(|s| {
            let f = mesh_loss_factors(gb, &sys.geometry, s, w, t);
            [f.sun_planet, f.ring_planet]
        })
    };
    let base = at(&gb, w, t);
    let with = |field: &str, value: f64| {
        let mut g = gb.clone();
        let mut losses = g.losses();
        match field {
            "roughness" => losses.flank_roughness = value,
            "viscosity" => losses.oil_viscosity = Some(value),
            "lubricant" => losses.lubricant_factor = value,
            _ => unreachable!(),
        }
        g.losses = Some(losses);
        g
    };
    let cases = [
        (at(&gb, w, 2.0 * t), 2f64.powf(0.2), "load doubled"),
        (at(&gb, 2.0 * w, t), 2f64.powf(-0.2), "speed doubled"),
        (
            at(&with("roughness", 1e-6), w, t),
            2f64.powf(0.25),
            "roughness doubled",
        ),
        (
            at(&with("viscosity", 2.0 * gb.mesh_oil_viscosity()), w, t),
            2f64.powf(-0.05),
            "viscosity doubled",
        ),
        (at(&with("lubricant", 0.8), w, t), 0.8, "X_L = 0.8"),
    ];
    for (changed, factor, what) in cases {
        for s in 0..2 {
            for k in 0..2 {
                let ratio = changed[s][k] / base[s][k];
                assert!(
                    (ratio - factor).abs() < 1e-12,
                    "{what}: {ratio} vs {factor}"
                );
            }
        }
    }
    // Magnitudes a designer expects of ground, oil-lubricated teeth: μ_mz·H_V of a few 1e-3
    // (μ_mz ≈ 0.03–0.06, H_V ≈ 0.1–0.3 for ε_α ≈ 1.5–1.8).
    for s in base.iter().flatten() {
        assert!((1e-3..1e-2).contains(s), "{s}");
    }
}

/// Torque balance of a planet: its two meshes' transverse forces on the line of action differ
/// by the loss torque on its spin over the base radius, (F_sun − F_ring)·r_bp = T_loss; without
/// losses they are equal (static equilibrium of the planet, docs/model.md §8).
#[test]
fn the_planet_loss_torques_split_the_planet_mesh_forces() {
    let gb = Gearbox::reference();
    for config in [ModelConfig::default(), lossy()] {
        let op = rated(&gb, &config);
        let sys = assemble(&gb, &config, &op).unwrap();
        let sol = statics::solve(&sys).unwrap();
        for stage in StageId::ALL {
            let planets = [gb.differential.planets, gb.encased.planets][stage.index()] as usize;
            let force = |kind: MeshKind| {
                sol.meshes
                    .iter()
                    .filter(|m| m.stage == stage && m.kind == kind)
                    .map(|m| m.force)
                    .sum::<f64>()
                    / planets as f64
            };
            let difference = force(MeshKind::External) - force(MeshKind::Internal);
            let expected = sys.losses.as_ref().map_or(0.0, |l| {
                let omega = sys.speeds.carrier;
                l.elements
                    .iter()
                    .filter(|e| {
                        matches!(e.source, LossSource::Meshes(s) | LossSource::PlanetBearings(s) if s == stage)
                    })
                    .map(|e| {
                        // The torque on the planet, against its spin (the Coulomb parts saturated).
                        e.viscous * e.ratio * omega
                            + (e.constant + e.per_input_torque * op.input_torque.abs())
                                * e.ratio.signum()
                    })
                    .sum::<f64>()
                    / planets as f64
                    / sys.geometry[stage.index()].planet_base_radius
            });
            let scale = sys.static_mesh_force[stage.index()].abs();
            // Sign: the loss torque on the planet turns it against its spin (clockwise relative
            // to H for the differential planets, counter-clockwise for the star planets), and
            // in both stages the sun pushes harder than the ring takes: F_sun − F_ring =
            // |T|/r_bp > 0 (asserted below with the losses). To 1e-6 of the mesh force.
            assert!(
                (difference - expected.abs()).abs() < 1e-6 * scale,
                "{stage:?} (losses {}): {difference} N vs {expected} N",
                config.losses
            );
            if config.losses {
                assert!(difference > 1e-3 * scale, "{stage:?}: {difference}");
            }
        }
    }
}

/// Steady running, free speed under the balancing load: the mean input power less the mean power
/// the elastic train delivers to the output shaft (its output torque from the pin forces and the
/// sleeve's twist, plus the losses' torque on H, times the output speed) equals the mean of the
/// reported losses within 1e-3 of the losses, and the speed holds (issue requirement; with the
/// loss forces left out of the elastic equation, the deformation would carry a d'Alembert share
/// of the loss torque and the delivered power would miss it).
#[test]
fn steady_running_balances_the_power_with_the_losses() {
    let gb = Gearbox::reference();
    let config = lossy();
    let op = rated(&gb, &config);
    for (mesh_model, settle, window) in [
        (MeshModel::Averaged, 0.5, 0.5),
        (MeshModel::Resolved, 0.05, 0.05),
    ] {
        let settings = Settings {
            speed_mode: SpeedMode::Free,
            mesh_model,
            ..Settings::default()
        };
        let mut stepper = Stepper::new(Simulator::new(&gb, &config, settings, &op).unwrap());
        stepper.step(settle, None, |_| {}).unwrap();
        let mut sums = PowerSums::from(settle);
        // The power the elastic train delivers to the output shaft: its output torque (pins,
        // sleeve, the losses' torque on H) times the output speed, by rectangles.
        let (mut delivered, mut previous) = (0.0, settle);
        stepper
            .step(window, None, |v| {
                sums.add(v);
                let [_, wo] = v
                    .system
                    .shaft_speeds(v.carrier_speed, v.velocity.as_slice());
                let torque = v.system.output_torque_at(
                    v.displacement.as_slice(),
                    v.velocity.as_slice(),
                    v.carrier_speed,
                    v.input_torque,
                );
                delivered += (v.time - previous) * torque * wo;
                previous = v.time;
            })
            .unwrap();
        let m = sums.mean().unwrap();
        let delivered = delivered / window;
        assert!(
            (m.input - delivered - m.loss_total).abs() < 1e-3 * m.loss_total,
            "{mesh_model:?}: P_in − P_delivered = {} W, losses {} W",
            m.input - delivered,
            m.loss_total
        );
        let efficiency = m.efficiency();
        assert!(
            (0.95..1.0).contains(&efficiency),
            "{mesh_model:?}: {efficiency}"
        );
        let speed = stepper.sim().carrier_speed() * stepper.sim().system().ratios.overall;
        assert!(
            (speed - op.input_speed).abs() < 1e-4 * op.input_speed,
            "{speed}"
        );
    }
}

/// Energy balance through a run-up from rest and a crash stop through zero to astern (free
/// speed, shaft-line inertias, a propeller law), both mesh models: the work of the shaft torques
/// on the rigid-body rotation less the losses, ∫(i·T_D − T_L − T_loss) Ω dt, equals the change
/// of its kinetic energy ½JΩ² (the rigid-body equation of docs/model.md §16.1; the elastic
/// motion does no work on it) to 1e-4 of the energy put through (discretization: the loss is
/// taken at the end of each step, the power here by trapezoids).
#[test]
fn run_up_and_crash_stop_balance_the_energy() {
    let gb = Gearbox::reference();
    let config = ModelConfig {
        losses: true,
        input_inertia: 20.0,
        output_inertia: 400.0,
        ..ModelConfig::default()
    };
    let r = rated(&gb, &config);
    let ratio = edgt::model::kinematics::Ratios::new(&gb).overall;
    let k = r.load_torque / (r.input_speed / ratio).powi(2);
    for mesh_model in [MeshModel::Averaged, MeshModel::Resolved] {
        // Run-up from rest at rated torque, then a crash stop: the engine reverses at t_r
        // (resolved: shorter, the same manoeuvre at its start).
        let (duration, reversal) = match mesh_model {
            MeshModel::Averaged => (4.0, 2.0),
            MeshModel::Resolved => (0.4, 0.2),
        };
        let op = OperatingPoint {
            input_speed: 0.0,
            input_torque: r.input_torque,
            load_torque: 0.0,
        };
        let settings = Settings {
            speed_mode: SpeedMode::Free,
            mesh_model,
            ..Settings::default()
        };
        let mut sim = Simulator::new(&gb, &config, settings, &op).unwrap();
        let j = sim.reduced_inertia();
        let (mut net, mut through) = (0.0, 0.0);
        let mut previous = (0.0, 0.0);
        let mut omega = 0.0f64;
        let mut min_speed = f64::INFINITY;
        let mut max_speed = 0.0f64;
        while sim.time() < duration - 1e-9 {
            let engine = if sim.time() >= reversal - 1e-9 {
                -r.input_torque
            } else {
                r.input_torque
            };
            sim.set_torques(engine, k * omega * omega.abs()).unwrap();
            sim.advance(1e-3, |v| {
                let w = v.carrier_speed;
                let p = (ratio * v.input_torque - v.load_torque) * w - v.losses.total();
                let h = v.time - previous.0;
                net += 0.5 * h * (p + previous.1);
                through += h * (ratio * v.input_torque * w).abs();
                previous = (v.time, p);
            })
            .unwrap();
            omega = sim.carrier_speed();
            min_speed = min_speed.min(omega);
            max_speed = max_speed.max(omega);
        }
        let stored = 0.5 * j * omega * omega;
        assert!(max_speed > 0.0 && min_speed < max_speed);
        if mesh_model == MeshModel::Averaged {
            assert!(
                min_speed < 0.0,
                "the crash stop reached astern: {min_speed}"
            );
        }
        assert!(
            (net - stored).abs() < 1e-4 * through,
            "{mesh_model:?}: ∫(P_in − P_out − P_loss) = {net} J, ½JΩ² = {stored} J, through {through} J"
        );
    }
}

/// Without losses nothing is lost and the efficiency is 1; with them the rated efficiency of
/// the reference gearbox is that of the README (97.7 %; regression value of this model).
#[test]
fn losses_are_off_in_the_lossless_model_and_cost_two_percent_at_rated() {
    let gb = Gearbox::reference();
    let lossless = assemble(
        &gb,
        &ModelConfig::default(),
        &rated(&gb, &ModelConfig::default()),
    )
    .unwrap();
    assert!(lossless.losses.is_none());
    let sys = assemble(&gb, &lossy(), &rated(&gb, &lossy())).unwrap();
    let p = sys
        .losses
        .as_ref()
        .unwrap()
        .powers(sys.speeds.carrier, sys.operating_point.input_torque);
    let input = sys.operating_point.input_torque * sys.operating_point.input_speed;
    let efficiency = 1.0 - p.total() / input;
    assert!((efficiency - 0.9773).abs() < 5e-4, "{efficiency}");
    // The README's breakdown [kW].
    for (got, want) in [
        (p.meshes[0], 4.94),
        (p.meshes[1], 3.29),
        (p.planet_bearings[0], 9.78),
        (p.planet_bearings[1], 4.27),
        (p.carrier_bearing, 0.40),
    ] {
        assert!((got / 1e3 - want).abs() < 0.006, "{got} W vs {want} kW");
    }
    // The output power is the input less the losses: the balancing load carries them.
    let output = sys.operating_point.load_torque * sys.speeds.carrier;
    assert!((input - output - p.total()).abs() < 1e-9 * input);
}
