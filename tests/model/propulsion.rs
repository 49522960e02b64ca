//! The propulsion partners as plain physics (`edgt::propulsion`): literature values of the
//! B-series, closed forms of the hull and the engine's governor, limiter and rack, and the
//! continuity of the four-quadrant propeller. Each test names where its expected values come
//! from.

use edgt::fmi2::partner::design_point;
use edgt::model::Gearbox;
use edgt::model::kinematics::Ratios;
use edgt::propulsion::engine::{EngineParams, EngineState, Gear};
use edgt::propulsion::hull::HullParams;
use edgt::propulsion::propeller::PropellerParams;
use edgt::propulsion::wageningen::BSeries;
use std::f64::consts::PI;

fn b4_55(pitch_ratio: f64) -> BSeries {
    BSeries {
        pitch_ratio,
        blade_area_ratio: 0.55,
        blades: 4.0,
    }
}

/// Literature: G. Kuiper, "The Wageningen Propeller Series", MARIN publication 92-001 (1992),
/// §9.3, worked optimisation example: a B4-55 at P/D = 1.0 works at J = 0.699 with
/// K_T = 0.181, K_Q = 0.0310, η_0 = 0.651 (values given to three digits: half a unit of the last
/// digit is the tolerance).
#[test]
fn b_series_matches_kuipers_worked_example() {
    let p = b4_55(1.0);
    let j = 0.699;
    assert!((p.kt(j) - 0.181).abs() <= 0.0005, "KT = {}", p.kt(j));
    assert!((p.kq(j) - 0.0310).abs() <= 0.00005, "KQ = {}", p.kq(j));
    assert!(
        (p.efficiency(j) - 0.651).abs() <= 0.0005,
        "eta = {}",
        p.efficiency(j)
    );
}

/// Closed-form properties of the regression: K_T falls with J through zero at J_0 (a root
/// found by bisection), more pitch gives more thrust and torque at the same J, and the
/// efficiency has its maximum inside (0, J_0) — the shape of every open-water diagram.
#[test]
fn b_series_open_water_curves_have_their_shape() {
    for pd in [0.6, 0.9, 1.2] {
        let p = b4_55(pd);
        let j0 = p.zero_thrust_advance();
        assert!(p.kt(j0).abs() < 1e-12, "KT(J0) = {}", p.kt(j0));
        let js: Vec<f64> = (0..=100).map(|k| k as f64 / 100.0 * j0).collect();
        assert!(js.windows(2).all(|w| p.kt(w[1]) < p.kt(w[0])), "KT falls");
        assert!(js.windows(2).all(|w| p.kq(w[1]) < p.kq(w[0])), "KQ falls");
        let best = js
            .iter()
            .copied()
            .max_by(|a, b| p.efficiency(*a).total_cmp(&p.efficiency(*b)))
            .unwrap();
        assert!(
            best > 0.5 * j0 && best < j0,
            "eta peaks at {best} of J0 = {j0}"
        );
        let q = b4_55(pd + 0.1);
        assert!(q.kt(0.3) > p.kt(0.3) && q.kq(0.3) > p.kq(0.3));
    }
}

fn propeller() -> PropellerParams {
    PropellerParams {
        diameter: 2.2,
        series: b4_55(0.9),
        wake_fraction: 0.2,
        thrust_deduction: 0.15,
        relative_rotative_efficiency: 1.0,
        water_density: 1025.0,
        astern_thrust: 0.65,
        astern_torque: 0.7,
    }
}

/// First quadrant: T = ρn²D⁴K_T(J), Q = ρn²D⁵K_Q(J)/η_R with J = V(1 − w)/(nD), the hull sees
/// T(1 − t) (the definitions of the open-water test and the thrust deduction).
#[test]
fn first_quadrant_is_the_open_water_definition() {
    let mut p = propeller();
    p.relative_rotative_efficiency = 1.02;
    let (omega, v) = (30.0, 8.0);
    let n = omega / (2.0 * PI);
    let j = v * 0.8 / (n * 2.2);
    let f = p.forces(omega, v, 1.0);
    let t = 1025.0 * n * n * 2.2f64.powi(4) * p.series.kt(j);
    let q = 1025.0 * n * n * 2.2f64.powi(5) * p.series.kq(j) / 1.02;
    assert!((f.thrust - t).abs() <= 1e-12 * t);
    assert!((f.torque - q).abs() <= 1e-12 * q);
    assert!((f.hull_thrust - 0.85 * t).abs() <= 1e-12 * t);
    assert!((f.advance_ratio - j).abs() < 1e-15);
    // Emergence scales both.
    let half = p.forces(omega, v, 0.5);
    assert!(
        (half.thrust - 0.5 * f.thrust).abs() < 1e-9 && (half.torque - 0.5 * f.torque).abs() < 1e-9
    );
}

/// The four-quadrant extension is continuous through n = 0 and V_a = 0 (module text of
/// `propeller.rs`), so a crash stop passes the quadrant borders without a jump; its signs are
/// those of a fixed-pitch propeller: astern rotation gives astern thrust and astern torque.
#[test]
fn four_quadrants_are_continuous_and_signed() {
    let p = propeller();
    let eps = 1e-7;
    for v in [-4.0, -1.0, 0.0, 1.0, 4.0, 9.0] {
        let a = p.forces(-eps, v, 1.0);
        let b = p.forces(eps, v, 1.0);
        assert!(
            (a.thrust - b.thrust).abs() < 1e-3,
            "n = 0 at V = {v}: {a:?} {b:?}"
        );
        assert!((a.torque - b.torque).abs() < 1e-3, "n = 0 at V = {v}");
    }
    for omega in [-30.0, -5.0, 5.0, 30.0] {
        let a = p.forces(omega, -1e-9, 1.0);
        let b = p.forces(omega, 1e-9, 1.0);
        let scale = p.forces(omega, 0.0, 1.0).thrust.abs();
        assert!(
            (a.thrust - b.thrust).abs() < 1e-6 * scale,
            "V = 0 at omega = {omega}"
        );
        assert!(
            (a.torque - b.torque).abs() < 1e-6 * scale,
            "V = 0 at omega = {omega}"
        );
    }
    // Crash stop (ship ahead, propeller astern): braking thrust and a torque against the
    // astern rotation; astern bollard: 65 % thrust, 70 % torque of ahead (the factors).
    let crash = p.forces(-30.0, 8.0, 1.0);
    assert!(crash.thrust < 0.0 && crash.torque < 0.0);
    let ahead = p.forces(30.0, 0.0, 1.0);
    let astern = p.forces(-30.0, 0.0, 1.0);
    assert!((astern.thrust + 0.65 * ahead.thrust).abs() < 1e-9 * ahead.thrust);
    assert!((astern.torque + 0.7 * ahead.torque).abs() < 1e-9 * ahead.torque);
    // Beyond zero thrust the first quadrant is held at J_0 (no windmilling).
    let light = p.forces(1.0, 9.0, 1.0);
    assert!(light.thrust.abs() < 1e-9 && light.torque > 0.0);
}

fn hull() -> HullParams {
    HullParams {
        mass: 1.0e6,
        added_mass_fraction: 0.07,
        design_speed: 9.0,
        design_resistance: 80.0e3,
    }
}

/// Closed form: from rest under constant thrust T, m' dV/dt = T − cV² gives
/// V(t) = V∞ tanh(t √(T c)/m'), V∞ = √(T/c) (separation of variables).
#[test]
fn hull_follows_the_tanh_closed_form_and_is_stable_at_any_step() {
    let h = hull();
    let (thrust, m): (f64, f64) = (60.0e3, 1.07e6);
    let c: f64 = 80.0e3 / 81.0;
    let v_inf = (thrust / c).sqrt();
    assert!((h.equilibrium_speed(thrust) - v_inf).abs() < 1e-12);
    assert!((h.resistance(v_inf) - thrust).abs() < 1e-6);
    let dt = 1e-3;
    let mut v = 0.0;
    for k in 1..=60_000 {
        v = h.step(v, thrust, dt);
        if k % 10_000 == 0 {
            let t = k as f64 * dt;
            let exact = v_inf * (t * (thrust * c).sqrt() / m).tanh();
            assert!((v - exact).abs() < 1e-4 * v_inf, "t = {t}: {v} vs {exact}");
        }
    }
    // A 100 s step neither overshoots nor oscillates.
    let mut v = 0.0;
    for _ in 0..20 {
        let next = h.step(v, thrust, 100.0);
        assert!(next >= v && next <= v_inf * (1.0 + 1e-12));
        v = next;
    }
    assert!((v - v_inf).abs() < 1e-6 * v_inf);
    // Astern thrust moves the ship astern, symmetric resistance.
    assert!((h.equilibrium_speed(-thrust) + v_inf).abs() < 1e-12);
}

fn engine() -> EngineParams {
    let rated_speed = 3000.0 * PI / 30.0;
    EngineParams {
        rated_power: 1.0e6,
        rated_speed,
        gain: 200.0,
        integral_time: 0.75,
        rack_time_constant: 0.05,
        torque_limit: vec![(0.0, 0.4), (0.6, 1.0), (1.0, 1.1)],
        friction_torque: 0.08,
        starter_torque: 0.3 * 1.0e6 / rated_speed,
        firing_speed: 0.12 * rated_speed,
        reversing_speed: 0.25 * rated_speed,
        reversing_delay: 2.0,
    }
}

/// Running ahead with the governor's integral and rack at `torque`.
fn running(torque: f64) -> EngineState {
    EngineState {
        integral: torque,
        torque,
        fired: true,
        gear: Gear::Ahead,
        neutral_time: 0.0,
    }
}

/// The limiter is the piecewise-linear curve through its points, held beyond the last
/// (definition), the same for astern rotation.
#[test]
fn torque_limit_interpolates_its_curve() {
    let e = engine();
    let tr = e.rated_torque();
    for (x, f) in [
        (0.0, 0.4),
        (0.3, 0.7),
        (0.6, 1.0),
        (0.8, 1.05),
        (1.0, 1.1),
        (1.3, 1.1),
    ] {
        let w = x * e.rated_speed;
        assert!((e.torque_limit(w) - f * tr).abs() < 1e-9 * tr, "x = {x}");
        assert!((e.torque_limit(-w) - f * tr).abs() < 1e-9 * tr);
    }
}

/// A curve falling to zero at the rated speed (3 × rated at 60 %, 0 at 100 %, legal
/// parameters): at exactly the rated speed the limit is exactly 0, never the −1.4e-12 N·m that
/// (b − a)·(x − x_a)/(x_b − x_a) gives when evaluated left to right, and the engine steps
/// there without a panic (the fuel band [−T_f, 0] is not empty).
#[test]
fn torque_limit_is_never_negative_at_a_breakpoint() {
    let mut e = engine();
    e.torque_limit = vec![(0.0, 0.4), (0.6, 3.0), (1.0, 0.0)];
    let w = e.rated_speed;
    assert_eq!(e.torque_limit(w), 0.0);
    for k in 0..=1000 {
        let x = 0.6 + 0.4 * k as f64 / 1000.0;
        assert!(e.torque_limit(x * w) >= 0.0, "x = {x}");
    }
    let s = e.step(running(1000.0), w, w, true, 1e-3);
    assert!(s.torque.is_finite() && s.torque <= 1000.0);
    let start = e.steady_start(w, w, true);
    assert_eq!(start.torque, 0.0, "the law's torque limited to T_lim = 0");
}

/// Rack lag: with the speed on its set-point the demand is the integral I, and the delivered
/// torque approaches it as I + (T0 − I)e^(−t/τ), exactly at every step (exponential update).
#[test]
fn rack_follows_its_first_order_lag() {
    let e = engine();
    let w = e.rated_speed;
    let start = EngineState {
        torque: 1000.0,
        ..running(3000.0)
    };
    let mut s = start;
    let dt = 1e-3;
    for k in 1..=200 {
        s = e.step(s, w, w, true, dt);
        let t = k as f64 * dt;
        let exact = 3000.0 + (1000.0 - 3000.0) * (-t / 0.05).exp();
        assert!((s.torque - exact).abs() < 1e-9, "t = {t}");
        assert_eq!(s.integral, 3000.0);
    }
}

/// Closed loop with an inertia J and a propeller law Q = k ω² (an integrating plant under PI
/// control): the integral action removes the speed error (zero steady-state error of a PI on
/// a type-0 load), and the integral settles at the load torque.
#[test]
fn governor_holds_the_set_point_without_offset() {
    let e = engine();
    let j = 25.0;
    let k = e.rated_torque() / (e.rated_speed * e.rated_speed);
    let set_point = 0.9 * e.rated_speed;
    let (mut w, mut s) = (0.8 * e.rated_speed, EngineState::default());
    let dt = 1e-4;
    for _ in 0..200_000 {
        s = e.step(s, w, set_point, true, dt);
        w += dt * (s.torque - k * w * w) / j;
    }
    assert!(
        (w - set_point).abs() < 1e-6 * set_point,
        "{w} vs {set_point}"
    );
    assert!((s.integral - k * set_point * set_point).abs() < 1e-3 * s.integral);
}

/// Anti-windup (conditional integration): while the demand is limited and the error pushes
/// further into the limit the integral stands still, so a load far beyond the limit leaves it
/// where it was and the release does not overshoot by the wound-up amount.
#[test]
fn integral_does_not_wind_up_at_the_limit() {
    let e = engine();
    let w = 0.5 * e.rated_speed;
    let limit = e.torque_limit(w);
    let mut s = EngineState {
        integral: 0.5 * limit,
        ..running(limit)
    };
    // The speed far below the set-point: the demand is clamped.
    for _ in 0..10_000 {
        s = e.step(s, w, e.rated_speed, true, 1e-3);
        assert!(s.torque <= limit * (1.0 + 1e-12));
    }
    assert_eq!(s.integral, 0.5 * limit, "the integral held still");
    // An error back inside the band integrates again.
    let s2 = e.step(s, e.rated_speed * 1.01, e.rated_speed, true, 1e-3);
    assert!(s2.integral < s.integral);
}

/// A diesel cannot brake harder than its friction: running ahead at rated speed with a lower
/// positive set-point, the demand is negative and the delivered torque falls to the braking
/// limit −T_f = −0.08 T_r and no further (the band's definition; the rack approaches it as
/// T_f·(1 − e^(−t/τ)) from zero), with the integral frozen there (anti-windup at the lower
/// end of the band) and the clutch staying ahead.
#[test]
fn fuel_cut_brakes_at_most_with_the_friction_torque() {
    let e = engine();
    let w = e.rated_speed;
    let friction = 0.08 * e.rated_torque();
    assert!((e.braking_limit(w) - friction).abs() < 1e-12 * friction);
    let mut s = running(0.0);
    let dt = 1e-3;
    for k in 1..=500 {
        s = e.step(s, w, 0.85 * w, true, dt);
        let t = k as f64 * dt;
        assert!(
            s.torque >= -friction * (1.0 + 1e-12),
            "t = {t}: {}",
            s.torque
        );
        let exact = -friction * (1.0 - (-t / 0.05).exp());
        assert!((s.torque - exact).abs() < 1e-9 * friction, "t = {t}");
        assert_eq!(s.integral, 0.0, "frozen while limited");
        assert_eq!(s.gear, Gear::Ahead);
    }
}

/// The braking limit is the friction torque from the firing speed up, linear down to zero at
/// crank standstill and zero when the crank turns backwards (friction opposes the motion; it
/// cannot drive the shaft astern).
#[test]
fn braking_limit_ramps_to_zero_at_standstill() {
    let e = engine();
    let friction = 0.08 * e.rated_torque();
    for (speed, want) in [
        (2.0 * e.rated_speed, friction),
        (e.firing_speed, friction),
        (0.5 * e.firing_speed, 0.5 * friction),
        (0.0, 0.0),
        (-e.firing_speed, 0.0),
    ] {
        assert!(
            (e.braking_limit(speed) - want).abs() < 1e-12 * friction,
            "{speed}"
        );
    }
    // A running engine at a set-point near zero holds the shaft's rotation, never reverses it.
    let s = e.step(running(0.0), 0.0, 1e-3, true, 1e-3);
    assert!(s.torque >= 0.0, "{}", s.torque);
}

/// Start and stop: stopped means no torque; from a start the starter cranks toward the
/// set-point's sense below the firing speed, then the engine fires and the governor works.
#[test]
fn starter_cranks_and_stop_cuts_the_fuel() {
    let e = engine();
    assert_eq!(
        e.step(running(500.0), 100.0, e.rated_speed, false, 1e-3),
        EngineState::default()
    );
    let crank = e.step(EngineState::default(), 0.0, e.rated_speed, true, 1e-3);
    assert_eq!(crank.torque, e.starter_torque);
    assert!(!crank.fired);
    assert_eq!(crank.gear, Gear::Ahead);
    let astern = e.step(EngineState::default(), 0.0, -e.rated_speed, true, 1e-3);
    assert_eq!(astern.torque, -e.starter_torque);
    assert_eq!(astern.gear, Gear::Astern);
    let idle = e.step(
        EngineState::default(),
        0.0,
        0.5 * e.firing_speed,
        true,
        1e-3,
    );
    assert_eq!(
        idle.torque, 0.0,
        "no start toward a set-point below the firing speed"
    );
    let fired = e.step(
        EngineState::default(),
        1.1 * e.firing_speed,
        e.rated_speed,
        true,
        1e-3,
    );
    assert!(fired.fired && fired.torque > 0.0 && fired.torque < e.starter_torque);
}

/// The reversing gear on a set-point reversal (the clutch logic of `engine.rs`): at speed the
/// clutch opens at once (no torque: no braking by the governor), stays open for the
/// reversing delay (2 s = 2000 steps of 1 ms, the shaft still above the reversing speed),
/// then the astern clutch engages against the shaft's rotation and the engine, restarted from
/// idle, builds up astern torque toward −T_lim(|ω|) with its rack lag. Below the reversing
/// speed the reversal engages at once; a zero set-point is neutral.
#[test]
fn a_reversal_declutches_waits_and_engages_astern() {
    let e = engine();
    let w = 0.7 * e.rated_speed;
    let dt = 1e-3;
    let mut s = running(e.rated_torque());
    let mut steps_in_neutral = 0;
    loop {
        s = e.step(s, w, -e.rated_speed, true, dt);
        if s.gear != Gear::Neutral {
            break;
        }
        assert_eq!(s.torque, 0.0);
        steps_in_neutral += 1;
        assert!(steps_in_neutral <= 2001, "still in neutral");
    }
    // 2000 steps of 1 ms sum to the delay to within rounding (one more step if just below).
    assert!(
        (2000..=2001).contains(&steps_in_neutral),
        "the reversing delay of 2 s: {steps_in_neutral} steps"
    );
    assert_eq!(s.gear, Gear::Astern);
    let limit = e.torque_limit(w);
    let first = -limit * (1.0 - (-dt / 0.05f64).exp());
    assert!(
        (s.torque - first).abs() < 1e-9 * limit,
        "{} vs {first}",
        s.torque
    );
    for _ in 0..1000 {
        s = e.step(s, w, -e.rated_speed, true, dt);
    }
    assert!((s.torque + limit).abs() < 1e-6 * limit, "{}", s.torque);
    // Slow enough: at once.
    let slow = e.step(
        running(100.0),
        0.2 * e.rated_speed,
        -e.rated_speed,
        true,
        dt,
    );
    assert_eq!(slow.gear, Gear::Astern);
    assert!(slow.torque < 0.0);
    // Zero set-point: neutral, no torque.
    let zero = e.step(running(100.0), w, 0.0, true, dt);
    assert_eq!((zero.gear, zero.torque), (Gear::Neutral, 0.0));
}

/// A crash stop of an inertia with a propeller law Q = k ω|ω| (the load always opposes the
/// rotation): full ahead, then the set-point reverses. The shaft coasts in neutral, is braked
/// through zero by the slipping astern clutch and settles astern at the set-point (the PI's
/// zero offset); the crank torque never brakes beyond the friction torque −T_f nor exceeds the
/// curve's largest value (the rack lags a falling limit, so the bound is the curve's maximum).
#[test]
fn crash_stop_reaches_astern() {
    let e = engine();
    let j = 25.0;
    let k = e.rated_torque() / (e.rated_speed * e.rated_speed);
    let mut w = e.rated_speed;
    let mut s = e.steady_start(w, w, true);
    assert!((s.torque - e.rated_torque()).abs() < 1e-9 * e.rated_torque());
    let dt = 1e-4;
    let (mut zero_at, mut astern_at) = (None, None);
    for n in 0..400_000 {
        let t = n as f64 * dt;
        s = e.step(s, w, -e.rated_speed, true, dt);
        let crank_torque = s.gear.sense() * s.torque;
        assert!(
            crank_torque >= -0.08 * e.rated_torque() * (1.0 + 1e-12)
                && crank_torque <= 1.1 * e.rated_torque() * (1.0 + 1e-12),
            "t = {t}: {crank_torque}"
        );
        if s.gear == Gear::Neutral {
            assert_eq!(s.torque, 0.0);
        }
        if s.gear == Gear::Astern && astern_at.is_none() {
            astern_at = Some(t);
        }
        w += dt * (s.torque - k * w * w.abs()) / j;
        if w <= 0.0 && zero_at.is_none() {
            zero_at = Some(t);
        }
    }
    let (astern_at, zero_at) = (astern_at.unwrap(), zero_at.unwrap());
    assert!(astern_at < zero_at, "{astern_at} {zero_at}");
    assert!(
        (w + e.rated_speed).abs() < 1e-4 * e.rated_speed,
        "astern at the set-point: {w}"
    );
}

/// The partners' defaults fit the reference gearbox: their propeller speed is the rated input
/// speed over the gearbox's ratio, and at the design ship speed the default propeller absorbs
/// the rated torque while the default hull's resistance equals its thrust T(1 − t).
#[test]
fn partner_defaults_fit_the_reference_gearbox() {
    let ratio = Ratios::new(&Gearbox::reference()).overall;
    let (v, hull_thrust) = design_point();
    let omega = 3000.0 * PI / 30.0 / ratio;
    let f = propeller().forces(omega, v, 1.0);
    assert!(
        (f.torque * omega - 1.0e6).abs() < 1e-6 * 1.0e6,
        "{}",
        f.torque * omega
    );
    assert!((f.hull_thrust - hull_thrust).abs() < 1e-9 * hull_thrust);
}
