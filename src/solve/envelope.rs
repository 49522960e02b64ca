//! The mesh-frequency content that the averaged mesh model does not simulate, taken from the
//! harmonic-balance steady state at an operating point: per mesh the dynamic mean square and
//! how far the force rises above and falls below its mean. The averaged model adds these to its
//! own (mean) forces, so envelopes and RMS values still see the mesh dynamics.

use crate::model::{Gearbox, ModelConfig, OperatingPoint, assemble, modes};
use crate::solve::harmonic::{self, HarmonicOrders};
use crate::solve::metrics::MeshStats;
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

/// Relative speed and torque changes within which an envelope stands for a new point (relative
/// to at least a tenth of the rated speed and torque, so that a run through a standstill does
/// not recompute at every step).
pub const SPEED_TOLERANCE: f64 = 0.01;
pub const TORQUE_TOLERANCE: f64 = 0.02;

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

/// Mesh-force statistics of the harmonic-balance steady state at `op` (default orders), for a
/// stable averaged system only.
pub fn steady_statistics(
    gb: &Gearbox,
    config: &ModelConfig,
    op: &OperatingPoint,
) -> Result<Vec<MeshStats>, EnvelopeError> {
    let sys = assemble(gb, config, op)?;
    let steady = harmonic::solve(&sys, HarmonicOrders::default());
    let roots = steady.as_ref().ok().and_then(|ss| ss.mean_system_roots());
    let st = modes::stability_reusing(&sys, roots)?;
    if st.unstable {
        return Err(EnvelopeError::Unstable {
            growth: st.max_relative_growth,
        });
    }
    Ok(steady?.mesh_stats(&sys))
}

/// The envelope of the last operating point tried, refreshed when the point moves beyond the
/// tolerances (a failed attempt is remembered too, so it is not repeated at every step).
#[derive(Debug, Clone, Default)]
pub struct EnvelopeCache {
    attempted: Option<OperatingPoint>,
    envelope: Option<Envelope>,
}

impl EnvelopeCache {
    /// Brings the cache to `op` unless the last attempt stands for it; the error of a new
    /// failed attempt is returned (the cache then holds no envelope).
    pub fn refresh(
        &mut self,
        gb: &Gearbox,
        config: &ModelConfig,
        op: &OperatingPoint,
        rated: Rated,
    ) -> Option<EnvelopeError> {
        if self
            .attempted
            .is_some_and(|p| covers(&p, op.input_speed, op.input_torque, rated))
        {
            return None;
        }
        self.attempted = Some(*op);
        match Envelope::at(gb, config, op) {
            Ok(e) => {
                self.envelope = Some(e);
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

    /// The operating point of the last attempt (what a saved state records).
    pub fn attempted(&self) -> Option<OperatingPoint> {
        self.attempted
    }

    /// Sets the cache to a recorded attempt and the envelope found there (none: it failed), so
    /// that a restored state continues with the same envelope as the run it was saved from.
    pub fn restore(&mut self, attempted: OperatingPoint, envelope: Option<Envelope>) {
        self.attempted = Some(attempted);
        self.envelope = envelope;
    }
}

/// Rated input speed [rad/s] and torque [N·m]: the floors of the refresh tolerances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rated {
    pub input_speed: f64,
    pub input_torque: f64,
}

fn covers(p: &OperatingPoint, input_speed: f64, input_torque: f64, rated: Rated) -> bool {
    (input_speed - p.input_speed).abs()
        <= SPEED_TOLERANCE * p.input_speed.abs().max(0.1 * rated.input_speed.abs())
        && (input_torque - p.input_torque).abs()
            <= TORQUE_TOLERANCE * p.input_torque.abs().max(0.1 * rated.input_torque.abs())
}
