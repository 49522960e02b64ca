//! The mesh-frequency content that the averaged mesh model does not simulate, taken from the
//! harmonic-balance steady state at an operating point: per mesh the dynamic mean square and
//! how far the force rises above and falls below its mean. The averaged model adds these to its
//! own (mean) forces, so envelopes and RMS values still see the mesh dynamics.
//!
//! The model is linear at given films: the steady state under the input torque T_D and the load
//! torque T_L is that of a base point plus (T_D − T_D0) and (T_L − T_L0) times the responses to
//! a unit input and a unit load torque (`EnvelopeBasis`: the base point's harmonic balance, and
//! on the first torque change one more solve with the two unit torques as right-hand sides).
//! The cache solves a new basis when the speed moves beyond its tolerance (error-controlled,
//! see `SPEED_TOLERANCE`), when a settled speed is away from the base, or when the input torque
//! leaves the base's band `FILM_BAND` or changes flank (the films and the losses are the base
//! point's in between), and otherwise only recombines the spectra: exact in the load torque,
//! and in the input torque to the films' change (`tests/model/envelope.rs` bounds it).

use crate::model::{Gearbox, ModelConfig, OperatingPoint, System, assemble, modes};
use crate::solve::harmonic::{self, HarmonicOrders, Spectrum};
use crate::solve::metrics::MeshStats;
use nalgebra::DVector;
use thiserror::Error;

/// One mesh's dynamic part at the steady state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshEnvelope {
    /// mean((F − F̄)²) [N²].
    pub dynamic_mean_square: f64,
    /// max F − F̄ ≥ 0 and min F − F̄ ≤ 0 [N].
    pub above: f64,
    pub below: f64,
}

/// The envelopes of every mesh at one operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    pub point: OperatingPoint,
    pub meshes: Vec<MeshEnvelope>,
}

#[derive(Debug, Error)]
pub enum EnvelopeError {
    #[error("{0}")]
    Assembly(#[from] crate::model::assembly::AssemblyError),
    #[error("{0}")]
    Modal(#[from] crate::model::modes::ModalError),
    #[error("the averaged system is unstable there (Re(lambda)/|lambda| = {growth:.3e})")]
    Unstable { growth: f64 },
    #[error("{0}")]
    Harmonic(#[from] crate::solve::harmonic::HarmonicError),
}

/// Relative speed change within which a basis stands for a new point (relative to at least a
/// tenth of the rated speed, so that a run through a standstill does not recompute at every
/// step): the tolerance a run starts with. It then follows the envelope (error control, as a
/// step size): after each basis that the speed asked for it is the relative speed step taken
/// times `CHANGE_TARGET` over the envelope's change from the previous basis, i.e. the step that
/// would have changed it by the target (by at most 2 from the tolerance in use, within
/// `MIN_SPEED_TOLERANCE` and `MAX_SPEED_TOLERANCE`), so resonance passages refresh finely and
/// flat stretches coarsely.
pub const SPEED_TOLERANCE: f64 = 0.01;
pub const MIN_SPEED_TOLERANCE: f64 = 0.005;
pub const MAX_SPEED_TOLERANCE: f64 = 0.04;
/// The envelope's change between consecutive bases that the tolerance aims at: the largest
/// change of a dynamic RMS or an excursion, relative to the largest span (above − below) or,
/// if more, `SPAN_FLOOR` times the largest static mesh force (near a standstill the envelope is
/// small beside the force it rides on, and its relative changes do not matter there).
pub const CHANGE_TARGET: f64 = 0.05;
pub const SPAN_FLOOR: f64 = 0.02;
/// A speed that stays within `SETTLE_BAND` (relative, with the same floor) for `SETTLE_TIME`
/// has settled: its basis is then solved at most `SETTLED_TOLERANCE` away from it, whatever
/// the tolerance has grown to, so the envelope of steady running is the steady state's there.
pub const SETTLE_BAND: f64 = 0.002;
pub const SETTLE_TIME: f64 = 0.2;
pub const SETTLED_TOLERANCE: f64 = 0.0025;
/// Relative change of the input torque and of the load torque (each relative to at least a
/// tenth of its rated value) within which an envelope stands; beyond either the basis's spectra
/// are recombined. The load torque acts on the mesh dynamics only through the mean loads of the
/// train's acceleration (at 3000 r/min its whole range, balanced to none, moves a dynamic RMS by
/// 8.5 %), hence its wider tolerance.
pub const TORQUE_TOLERANCE: f64 = 0.02;
pub const LOAD_TORQUE_TOLERANCE: f64 = 0.1;
/// Relative input-torque change (with the same floor) within which a basis's films and losses
/// stand for the point's: beyond it, or where the loaded flank changes, a new basis is solved.
pub const FILM_BAND: f64 = 0.25;

impl Envelope {
    /// The steady-state envelopes at `op` (harmonic balance at the default orders).
    pub fn at(
        gb: &Gearbox,
        config: &ModelConfig,
        op: &OperatingPoint,
    ) -> Result<Envelope, EnvelopeError> {
        let meshes = steady_statistics(gb, config, op)?
            .iter()
            .map(|m| MeshEnvelope {
                dynamic_mean_square: m.rms_dynamic * m.rms_dynamic,
                above: (m.max - m.mean).max(0.0),
                below: (m.min - m.mean).min(0.0),
            })
            .collect();
        Ok(Envelope { point: *op, meshes })
    }
}

impl Envelope {
    /// Per mesh, how far the steady state's force swings from its mean towards zero [N, ≥ 0]:
    /// below the mean on the drive flank (positive forces), above it on the coast flank
    /// (negative forces, a negative input torque: astern).
    pub fn excursions_towards_zero(&self) -> Vec<f64> {
        let coast = crate::model::system::loaded_flank(self.point.input_torque) < 0.0;
        self.meshes
            .iter()
            .map(|m| if coast { m.above } else { -m.below })
            .collect()
    }
}

/// The steady state's mesh-force spectra at a base point and, once a torque change asks for
/// them, their responses to a unit input torque and a unit load torque at the base point's films
/// and losses: the envelope at other torques of the same speed is their combination
/// (`envelope`).
#[derive(Debug, Clone)]
pub struct EnvelopeBasis {
    base: OperatingPoint,
    /// The system assembled at the base point (for the responses).
    system: System,
    /// Per mesh at the base point.
    spectra: Vec<Spectrum>,
    /// Per mesh: [per N·m of input torque, per N·m of load torque] (solved on first need).
    responses: Option<Vec<[Spectrum; 2]>>,
}

impl EnvelopeBasis {
    /// The basis at `op` (harmonic balance at the default orders, for a stable averaged system
    /// only).
    pub fn at(
        gb: &Gearbox,
        config: &ModelConfig,
        op: &OperatingPoint,
    ) -> Result<EnvelopeBasis, EnvelopeError> {
        let (system, steady) = stable_steady_state(gb, config, op)?;
        let spectra = (0..system.meshes.len())
            .map(|j| steady.mesh_force_spectrum(j))
            .collect();
        Ok(EnvelopeBasis {
            base: *op,
            system,
            spectra,
            responses: None,
        })
    }

    /// The operating point the basis was solved at.
    pub fn base(&self) -> OperatingPoint {
        self.base
    }

    /// The largest static mesh force T/(N r_b) of the base point's meshes [N].
    pub fn largest_static_force(&self) -> f64 {
        self.system
            .meshes
            .iter()
            .map(|m| m.static_force.abs())
            .fold(0.0, f64::max)
    }

    /// The envelope at the base speed and the given torques (at the base point's own torques
    /// `Envelope::at` of that point, to round-off); elsewhere the torque responses are solved
    /// first if they are not yet.
    pub fn envelope(
        &mut self,
        input_torque: f64,
        load_torque: f64,
    ) -> Result<Envelope, EnvelopeError> {
        let (dd, dl) = (
            input_torque - self.base.input_torque,
            load_torque - self.base.load_torque,
        );
        if (dd != 0.0 || dl != 0.0) && self.responses.is_none() {
            self.responses = Some(self.torque_responses()?);
        }
        let meshes = self
            .spectra
            .iter()
            .enumerate()
            .map(|(j, own)| {
                let sp = match &self.responses {
                    Some(r) => {
                        let [per_input, per_load] = &r[j];
                        Spectrum::combination(own, &[(per_input, dd), (per_load, dl)])
                    }
                    None => own.clone(),
                };
                let (max, min) = sp.extremes();
                let mean = sp.mean();
                MeshEnvelope {
                    dynamic_mean_square: sp.dynamic_mean_square().max(0.0),
                    above: (max - mean).max(0.0),
                    below: (min - mean).min(0.0),
                }
            })
            .collect();
        Ok(Envelope {
            point: OperatingPoint {
                input_torque,
                load_torque,
                ..self.base
            },
            meshes,
        })
    }

    /// Per mesh the force spectra per N·m of input and of load torque: the torques enter the
    /// force vector as in `assemble`, +T_D on the sun's rotation, −T_L on the carrier's.
    fn torque_responses(&self) -> Result<Vec<[Spectrum; 2]>, EnvelopeError> {
        let sys = &self.system;
        let theta = crate::model::dofs::THETA;
        let mut input = DVector::zeros(sys.dof());
        input[sys.layout.sun1 + theta] = 1.0;
        let mut load = DVector::zeros(sys.dof());
        load[sys.layout.carrier + theta] = -1.0;
        let unit = harmonic::solve_load_responses(sys, HarmonicOrders::default(), &[input, load])?;
        Ok((0..sys.meshes.len())
            .map(|j| {
                [
                    unit[0].mesh_force_spectrum(j),
                    unit[1].mesh_force_spectrum(j),
                ]
            })
            .collect())
    }
}

/// Mesh-force statistics of the harmonic-balance steady state at `op` (default orders), for a
/// stable averaged system only.
pub fn steady_statistics(
    gb: &Gearbox,
    config: &ModelConfig,
    op: &OperatingPoint,
) -> Result<Vec<MeshStats>, EnvelopeError> {
    let (sys, steady) = stable_steady_state(gb, config, op)?;
    Ok(steady.mesh_stats(&sys))
}

/// The system assembled at `op` and its harmonic-balance steady state (default orders), for a
/// stable averaged system only (the stability check reuses the solve's mean-system roots).
fn stable_steady_state(
    gb: &Gearbox,
    config: &ModelConfig,
    op: &OperatingPoint,
) -> Result<(System, harmonic::SteadyState), EnvelopeError> {
    let sys = assemble(gb, config, op)?;
    let steady = harmonic::solve(&sys, HarmonicOrders::default());
    let roots = steady.as_ref().ok().and_then(|ss| ss.mean_system_roots());
    let st = modes::stability_reusing(&sys, roots)?;
    if st.unstable {
        return Err(EnvelopeError::Unstable {
            growth: st.max_relative_growth,
        });
    }
    Ok((sys, steady?))
}

/// The envelope in use: a basis solved at the last base point tried and the envelope
/// recombined from it at the last torques, refreshed when the point moves beyond the tolerances
/// (a failed attempt is remembered too, so it is not repeated at every step).
#[derive(Debug, Clone, Default)]
pub struct EnvelopeCache {
    /// The base point of the last basis tried.
    attempted: Option<OperatingPoint>,
    /// Its basis (none where it failed, and after `restore` until a recombination needs it).
    basis: Option<EnvelopeBasis>,
    envelope: Option<Envelope>,
    /// The state of the refresh rule (what a saved state records besides the envelope).
    rule: RefreshRule,
}

/// The adaptive part of the refresh rule: the present speed tolerance, the envelope at the
/// last basis's own torques (the reference of the next tolerance update), and where and when
/// the speed last left the settling band.
#[derive(Debug, Clone, PartialEq)]
pub struct RefreshRule {
    pub speed_tolerance: f64,
    pub at_base: Option<Vec<MeshEnvelope>>,
    /// (input speed [rad/s], time [s]).
    pub anchor: Option<(f64, f64)>,
}

impl Default for RefreshRule {
    fn default() -> Self {
        RefreshRule {
            speed_tolerance: SPEED_TOLERANCE,
            at_base: None,
            anchor: None,
        }
    }
}

impl EnvelopeCache {
    /// Brings the cache to `op` at time `time`: a new basis where the speed has moved beyond
    /// the tolerance (or settled away from the basis), the loaded flank or the films' band has
    /// changed (the error of a new failed attempt is returned; the cache then holds no
    /// envelope), a recombination where only the torques have moved beyond their tolerance.
    pub fn refresh(
        &mut self,
        gb: &Gearbox,
        config: &ModelConfig,
        op: &OperatingPoint,
        time: f64,
        rated: Rated,
    ) -> Option<EnvelopeError> {
        let scale = |speed: f64| speed.abs().max(0.1 * rated.input_speed.abs());
        let rule = &mut self.rule;
        match rule.anchor {
            Some((speed, _)) if (op.input_speed - speed).abs() <= SETTLE_BAND * scale(speed) => {}
            _ => rule.anchor = Some((op.input_speed, time)),
        }
        let settled = rule
            .anchor
            .is_some_and(|(_, since)| time - since >= SETTLE_TIME);
        let base_stands = self.attempted.is_some_and(|base| {
            basis_covers(&base, op, rated, rule.speed_tolerance)
                && !(settled
                    && (op.input_speed - base.input_speed).abs()
                        > SETTLED_TOLERANCE * scale(base.input_speed))
        });
        // The relative speed step from the last base, where the speed (not the torque's band
        // or flank, nor settling) asks for the new basis: the step the tolerance learns from.
        let speed_step = self.attempted.and_then(|base| {
            let step = (op.input_speed - base.input_speed).abs() / scale(base.input_speed);
            let torque_stands = torque_in_band(&base, op, rated);
            (step > rule.speed_tolerance && torque_stands).then_some(step)
        });
        if !base_stands {
            let previous = self.attempted.replace(*op);
            self.envelope = None;
            self.basis = None;
            return match EnvelopeBasis::at(gb, config, op)
                .and_then(|mut b| Ok((b.envelope(op.input_torque, op.load_torque)?, b)))
            {
                Ok((envelope, basis)) => {
                    let learn = previous.and(speed_step);
                    if let (Some(step), Some(before)) = (learn, rule.at_base.as_ref()) {
                        let floor = SPAN_FLOOR * basis.largest_static_force();
                        let change = envelope_change(before, &envelope.meshes, floor);
                        // The step that would have changed it by the target, from the step
                        // actually taken (more than the tolerance where the speed moved on
                        // while no envelope was looked for, in a resolved stretch), by at most
                        // 2 from the tolerance in use.
                        let wanted = if change > 0.0 {
                            step * CHANGE_TARGET / change
                        } else {
                            f64::INFINITY
                        };
                        let tolerance = rule.speed_tolerance;
                        rule.speed_tolerance = wanted
                            .clamp(0.5 * tolerance, 2.0 * tolerance)
                            .clamp(MIN_SPEED_TOLERANCE, MAX_SPEED_TOLERANCE);
                    }
                    rule.at_base = Some(envelope.meshes.clone());
                    self.envelope = Some(envelope);
                    self.basis = Some(basis);
                    None
                }
                Err(e) => {
                    rule.at_base = None;
                    Some(e)
                }
            };
        }
        let Some(current) = &self.envelope else {
            // The base point failed: nothing to recombine.
            return None;
        };
        if torques_covered(&current.point, op, rated) {
            return None;
        }
        if self.basis.is_none() {
            // Restored from a saved state: the same basis again (a deterministic solve at the
            // recorded base point).
            let base = self.attempted.expect("a basis was attempted");
            match EnvelopeBasis::at(gb, config, &base) {
                Ok(basis) => self.basis = Some(basis),
                Err(e) => {
                    self.envelope = None;
                    return Some(e);
                }
            }
        }
        let basis = self.basis.as_mut().expect("solved above");
        match basis.envelope(op.input_torque, op.load_torque) {
            Ok(envelope) => {
                self.envelope = Some(envelope);
                None
            }
            Err(e) => {
                self.envelope = None;
                Some(e)
            }
        }
    }

    pub fn current(&self) -> Option<&Envelope> {
        self.envelope.as_ref()
    }

    /// The base point of the last basis tried (what a saved state records with the envelope).
    pub fn attempted(&self) -> Option<OperatingPoint> {
        self.attempted
    }

    /// The refresh rule's state (what a saved state records with the envelope).
    pub fn rule(&self) -> &RefreshRule {
        &self.rule
    }

    /// Sets the cache to a recorded base point, the envelope in use (none: the base point
    /// failed) and the refresh rule's state, so that a restored state continues with the same
    /// envelopes as the run it was saved from; the basis is solved again only if a later torque
    /// change needs it.
    pub fn restore(
        &mut self,
        attempted: OperatingPoint,
        envelope: Option<Envelope>,
        rule: RefreshRule,
    ) {
        self.attempted = Some(attempted);
        self.basis = None;
        self.envelope = envelope;
        self.rule = rule;
    }
}

/// The largest change of a dynamic RMS or an excursion between two envelopes of the same
/// meshes, relative to the largest span (above − below) of either or `floor` if more (0 where
/// both are empty and the floor is 0).
fn envelope_change(a: &[MeshEnvelope], b: &[MeshEnvelope], floor: f64) -> f64 {
    let span = a
        .iter()
        .chain(b)
        .map(|m| m.above - m.below)
        .fold(floor, f64::max);
    if !(span > 0.0) {
        return 0.0;
    }
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let rms = (x.dynamic_mean_square.sqrt() - y.dynamic_mean_square.sqrt()).abs();
            rms.max((x.above - y.above).abs())
                .max((x.below - y.below).abs())
        })
        .fold(0.0_f64, f64::max)
        / span
}

/// Rated input speed [rad/s] and torques [N·m]: the floors of the refresh tolerances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rated {
    pub input_speed: f64,
    pub input_torque: f64,
    /// The load torque balancing the rated input torque (the overall ratio times it) [N·m].
    pub load_torque: f64,
}

/// Whether a basis solved at `base` stands for `op`: the speed within the relative
/// `speed_tolerance` (relative to at least a tenth of the rated speed) and the input torque in
/// the base's band (`torque_in_band`).
fn basis_covers(
    base: &OperatingPoint,
    op: &OperatingPoint,
    rated: Rated,
    speed_tolerance: f64,
) -> bool {
    (op.input_speed - base.input_speed).abs()
        <= speed_tolerance * base.input_speed.abs().max(0.1 * rated.input_speed.abs())
        && torque_in_band(base, op, rated)
}

/// The input torque on the base's flank and within `FILM_BAND` of it (relative to at least a
/// tenth of the rated torque): the base's films and losses stand.
fn torque_in_band(base: &OperatingPoint, op: &OperatingPoint, rated: Rated) -> bool {
    crate::model::system::loaded_flank(op.input_torque)
        == crate::model::system::loaded_flank(base.input_torque)
        && (op.input_torque - base.input_torque).abs()
            <= FILM_BAND * base.input_torque.abs().max(0.1 * rated.input_torque.abs())
}

/// Whether an envelope recombined at `p` stands for the torques of `op`: the input torque within
/// `TORQUE_TOLERANCE`, the load torque within `LOAD_TORQUE_TOLERANCE` of its value at `p`, each
/// relative to at least a tenth of its rated value.
fn torques_covered(p: &OperatingPoint, op: &OperatingPoint, rated: Rated) -> bool {
    let load_floor = 0.1 * rated.load_torque.abs();
    (op.input_torque - p.input_torque).abs()
        <= TORQUE_TOLERANCE * p.input_torque.abs().max(0.1 * rated.input_torque.abs())
        && (op.load_torque - p.load_torque).abs()
            <= LOAD_TORQUE_TOLERANCE * p.load_torque.abs().max(load_floor)
}
