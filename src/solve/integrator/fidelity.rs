//! The averaged mesh model's resolved stretches (docs/model.md §16.8): its linear,
//! time-invariant step holds while every mesh stays on the flank the torque loads with margin.
//! Where that fails — the torque's flank about to change, a mesh off its loaded flank, or a mean
//! mesh force below its margin (the largest of a tenth of the stage's rated static force, twice
//! the force the transmission error alone drives, k0·E, and 1.5 times the steady state's
//! excursion from its mean towards zero where the caller knows it, `set_dynamic_excursions`) —
//! it runs the
//! resolved model
//! (mesh-frequency excitation and tooth contact, the resolved step rule) until every mesh is
//! back on its flank with a larger margin and at least `MIN_RESOLVED` has passed. Nothing steps
//! at either switch: the state is the same physics's, the acceleration is made consistent.

use super::{MeshModel, Simulator};
use crate::model::assembly::loaded_flank;
use crate::model::kinematics;
use crate::solve::galpha::Contact;

/// A mesh force below its margin starts a resolved stretch: this share of its stage's rated
/// static force, or this many times k0·E if that is more.
const ENTER_SHARE: f64 = 0.1;
const ENTER_ERRORS: f64 = 2.0;
/// The steady state's excursion below the mean counts with this factor in the margin.
const EXCURSION_ROOM: f64 = 1.5;
/// A resolved stretch ends once every mesh force is above twice its margin (hysteresis).
const LEAVE_FACTOR: f64 = 2.0;
/// The shortest resolved stretch [s]: impacts and their ringing settle in it.
const MIN_RESOLVED: f64 = 0.02;

impl Simulator {
    /// Whether the averaged model is in a resolved stretch (always false for the resolved
    /// model, which is resolved throughout).
    pub fn resolving(&self) -> bool {
        self.state.resolving
    }

    /// The averaged model's knowledge of the mesh dynamics it does not simulate: per mesh, how
    /// far the steady state's force swings from its mean towards zero [N]
    /// (`Envelope::excursions_towards_zero`; empty: none known). A mean force closer to zero
    /// than that starts a resolved stretch too.
    pub fn set_dynamic_excursions(&mut self, towards_zero: &[f64]) {
        self.excursions.clear();
        self.excursions.extend(towards_zero.iter().map(|x| x.abs()));
    }

    /// Whether this step's mesh forces carry the mesh dynamics and the contact (the resolved
    /// model, or a resolved stretch of the averaged one).
    pub fn resolved_now(&self) -> bool {
        self.settings.mesh_model == MeshModel::Resolved || self.state.resolving
    }

    /// Starts or ends a resolved stretch of the averaged model where the criteria say so; true
    /// if it did (the step plan changes with it).
    pub(super) fn update_fidelity(&mut self) -> Result<bool, super::SimError> {
        if self.settings.mesh_model != MeshModel::Averaged {
            return Ok(false);
        }
        let want = self.linear_step_fails();
        let now = self.state.time;
        if want == self.state.resolving || (!want && now - self.state.resolved_since < MIN_RESOLVED)
        {
            return Ok(false);
        }
        // From the subspace step, whose films follow the moment, the resolved step takes the
        // films of the moment as its assembly (nothing to carry over).
        if want && self.film_deviation()?.is_some_and(|d| d > 0.0) {
            self.reassemble(false)?;
        }
        self.state.resolving = want;
        if want {
            self.state.resolved_since = now;
        }
        self.core.set_excitation(want);
        let (phi, omega) = (self.state.carrier_angle, self.state.carrier_speed);
        let t = self.state.time;
        self.apply_force(t, omega);
        // The acceleration and the history term of the state as it is, with or without the
        // mesh excitation (the exact step does not read them; the resolved one does).
        self.core.reinitialize(phi, omega);
        Ok(true)
    }

    /// Whether the linear step would misrepresent the next interval.
    fn linear_step_fails(&self) -> bool {
        let (td, _) = self.torques_at(self.state.time);
        if loaded_flank(td) != loaded_flank(self.state.assembled_input_torque)
            || self
                .core
                .contact_states()
                .iter()
                .any(|c| *c != Contact::Loaded)
        {
            return true;
        }
        let factor = if self.state.resolving {
            LEAVE_FACTOR
        } else {
            1.0
        };
        self.core
            .mesh_forces()
            .iter()
            .zip(&self.sys.meshes)
            .zip(&self.margins)
            .enumerate()
            .any(|(j, ((f, m), margin))| {
                // With room for the mean force's change within a step and for an envelope of a
                // nearby operating point.
                let excursion = EXCURSION_ROOM * self.excursions.get(j).copied().unwrap_or(0.0);
                !(f * m.flank >= factor * margin.max(excursion))
            })
    }
}

/// The margin of every mesh of a system: the larger of `ENTER_SHARE` of its stage's rated static
/// force and `ENTER_ERRORS` times k0·E (transverse) [N].
pub(super) fn margins(gb: &crate::model::Gearbox, sys: &crate::model::System) -> Vec<f64> {
    let rating = gb.rating();
    let rated = kinematics::input_torque(
        rating.power,
        kinematics::rpm_to_rad_s(rating.input_speed_rpm),
    );
    let g = &sys.geometry;
    let (f1, f2) = kinematics::static_mesh_forces(gb, &g[0], &g[1], rated);
    let rated_force = [f1.abs(), f2.abs()];
    sys.meshes
        .iter()
        .map(|m| {
            let by_error = ENTER_ERRORS * m.k0 * m.error_amplitude * m.cos_base_helix;
            (ENTER_SHARE * rated_force[m.stage.index()]).max(by_error)
        })
        .collect()
}
