//! When and how the speed- and load-dependent terms are re-assembled.
//!
//! * **When.** The oil-film coefficients (journal bearings: planets and carrier) and the
//!   gyroscopic terms depend on the carrier speed; they are refreshed when it has moved by more
//!   than `Settings::speed_tolerance` relative to max(|Ω|, |Ω_a|, Ω_floor), where Ω_floor is the
//!   carrier speed at which the fastest journal reaches `model.min_journal_speed` (below it the
//!   coefficients change linearly with the speed, `Coefficients::with_rotation`). The planet
//!   bearings are oriented along their static load, which the input torque and the centrifugal
//!   force set; they are refreshed when a load direction has turned by more than
//!   `Settings::load_tolerance` rad (modulo π: the coefficients of a bearing and of the opposite
//!   load direction are the same) or, self-consistent bearings, when a load magnitude has
//!   changed by more than that fraction.
//! * **How.** The new system is assembled at the current speed and torques, and the elastic
//!   state is carried over quasi-statically: d ← d + q*_new − q*_old, where q* are the static
//!   deflections of the old and the new system under the same current force. The static forces
//!   (mesh and bearing reactions, fixed by equilibrium) therefore stay continuous and no impulse
//!   is put into the motion: the deflection follows the stiffness change as it would when the
//!   change is slow against the bearing dynamics. The velocity is kept; the acceleration follows
//!   from the equation of motion.
//! * **The loaded flank.** Its sign follows the torque (the mean stiffness in K̄ is the loaded
//!   flank's, the bearings are oriented along their load). The coordinates are the drive
//!   flank's in either assembly (the coast flank a backlash away, `System::gap_force`), so the
//!   contact states carry over unchanged. With contact (the resolved model, or the averaged
//!   model's resolved stretch, `fidelity.rs`) the teeth stay where they are when the flank
//!   changes — they cross the backlash by themselves; a transfer of the mesh deflection would
//!   move them across it — and only the rest is carried over, with the old flank's meshes in
//!   both static solutions.
//! * The natural frequencies that set the step (an eigenvalue problem, the costly part) are
//!   refreshed only when the speed has moved by `MODAL_REFRESH` since they were computed.

use super::{ForceBasis, SimError, Simulator, linear_model};
use crate::model::assembly::{loaded_flank, planet_bearing_loads};
use crate::model::params::BearingMode;
use crate::model::{
    CarrierSupport, Gearbox, ModelConfig, OperatingPoint, PlanetSupport, System, assemble,
    kinematics, statics,
};
use crate::solve::galpha::GeneralizedAlpha;
use nalgebra::Vector2;
use std::f64::consts::PI;

/// Relative speed change after which the step rule's natural frequencies are recomputed.
const MODAL_REFRESH: f64 = 0.1;
/// Relative change of a planet film (stiffness or damping, Frobenius norm), or with losses of
/// the speed or the input torque, after which the averaged model in the axisymmetric subspace
/// renews its reference assembly (the films follow the moment in between, and the losses'
/// friction coefficients and eccentricities too, `maybe_renew_losses`; their split between the
/// members is the reference's). Measured in a run-up from 60 % speed: the same output torque to
/// 1e-6 of its peak with 0.05 and 0.5 without losses; with the losses, from 36 % to full torque,
/// the reference renewed for the torque keeps the output torque within 0.07 % of the resolved
/// model's (0.12 % with the split of the 36 % reference).
const REFERENCE_TOLERANCE: f64 = 0.25;

/// Undamped natural frequencies for the step rule (empty if the eigenvalue problem fails: the
/// mesh harmonic alone then sets the step).
pub(super) fn natural_frequencies(sys: &System) -> Result<Vec<f64>, SimError> {
    // A failed eigen-solve is an error, not an empty modal band (which would silently drop
    // the resolved natural frequencies from the step rule).
    Ok(crate::model::modes::natural_frequencies(sys)?)
}

/// Carrier speed at which the fastest journal bearing of a gearbox reaches the low-speed hold
/// [rad/s] (`overall_ratio` the input speed per carrier speed).
pub(super) fn speed_floor_of(gb: &Gearbox, config: &ModelConfig, overall_ratio: f64) -> f64 {
    let per_carrier = kinematics::speeds(gb, overall_ratio);
    let mut fastest: f64 = 1.0; // the carrier bearing turns with the carrier
    if config.planet_support == PlanetSupport::Journal {
        fastest = fastest
            .max(per_carrier.planet_relative.abs())
            .max(per_carrier.star_planet.abs());
    }
    gb.model.min_journal_speed / fastest
}

/// |now − then| beyond `tol` × max(|now|, |then|, floor).
fn moved(now: f64, then: f64, tol: f64, floor: f64) -> bool {
    (now - then).abs() > tol * now.abs().max(then.abs()).max(floor)
}

/// Angle between two load directions modulo π [rad] (a zero load has the direction +η, as in
/// the assembly).
fn turned(now: Vector2<f64>, then: Vector2<f64>) -> f64 {
    let angle = |l: Vector2<f64>| {
        if l.norm() > 0.0 {
            l.y.atan2(l.x)
        } else {
            0.5 * PI
        }
    };
    let d = angle(now) - angle(then);
    (d - PI * (d / PI).round()).abs()
}

/// A system with the mean mesh stiffness of every mesh's other flank instead of its loaded one
/// (for the static deflections of a flank change under the old flank's contact).
fn with_other_flanks_loaded(sys: &System) -> System {
    let mut other = sys.clone();
    for m in &sys.meshes {
        other.stiffness.ger(-m.k0, &m.w, &m.w, 1.0);
        other.stiffness.ger(m.k0, &m.other.w, &m.other.w, 1.0);
    }
    other
}

impl Simulator {
    /// Whether any assembled term depends on the carrier speed (the centrifugal force does not
    /// count: it is rescaled at every step).
    fn speed_dependent(&self) -> bool {
        self.config.planet_support == PlanetSupport::Journal
            || self.config.carrier_support == CarrierSupport::Journal
            || self.config.gyroscopic
    }

    /// Carrier speed at which the fastest journal bearing reaches the low-speed hold [rad/s]
    /// (`speed_floor_of`, fixed for a simulator).
    pub(super) fn speed_floor(&self) -> f64 {
        self.speed_floor
    }

    fn needs_reassembly(&mut self) -> Result<bool, SimError> {
        let (td, _) = self.torques_at(self.state.time);
        // The loaded flank changes with the sign of the torque (every support type).
        if loaded_flank(td) != loaded_flank(self.state.assembled_input_torque) {
            return Ok(true);
        }
        let floor = self.speed_floor();
        if let Some(deviation) = self.film_deviation()? {
            // The averaged model in the axisymmetric subspace: the films and the rotating frame
            // follow the speed and the load; the assembly is their reference, renewed when they
            // have moved far from it, or, with losses, for the losses' split between the
            // members (their total follows the moment).
            let s = &self.state;
            let torque_floor = 1e-2 * self.rated_input_torque();
            return Ok(deviation > REFERENCE_TOLERANCE
                || (self.config.losses
                    && (moved(
                        s.carrier_speed,
                        s.assembled_speed,
                        REFERENCE_TOLERANCE,
                        floor,
                    ) || moved(
                        td.abs(),
                        s.assembled_input_torque.abs(),
                        REFERENCE_TOLERANCE,
                        torque_floor,
                    ))));
        }
        Ok(self.assembly_outdated(td, floor))
    }

    /// Whether the speed or a bearing load has moved from the assembled point by more than
    /// the settings' tolerances.
    fn assembly_outdated(&self, td: f64, floor: f64) -> bool {
        let s = &self.state;
        if self.speed_dependent()
            && moved(
                s.carrier_speed,
                s.assembled_speed,
                self.settings.speed_tolerance,
                floor,
            )
        {
            return true;
        }
        if self.config.planet_support != PlanetSupport::Journal {
            return false;
        }
        let geometry = &self.sys.geometry;
        let now = planet_bearing_loads(&self.gearbox, geometry, td, s.carrier_speed);
        let then = planet_bearing_loads(
            &self.gearbox,
            geometry,
            s.assembled_input_torque,
            s.assembled_speed,
        );
        let tol = self.settings.load_tolerance;
        let modes = [
            self.gearbox.differential.planet_bearing.mode,
            self.gearbox.encased.planet_bearing.mode,
        ];
        (0..2).any(|k| {
            turned(now[k], then[k]) > tol
                || (modes[k] == BearingMode::SelfConsistent
                    && moved(now[k].norm(), then[k].norm(), tol, 0.0))
        })
    }

    /// Re-assembles if the speed or a bearing load has moved enough; true if it did.
    pub(super) fn maybe_reassemble(&mut self) -> Result<bool, SimError> {
        if !self.needs_reassembly()? {
            self.maybe_renew_losses();
            return Ok(false);
        }
        // In the subspace the films have followed the moment: the state is already the new
        // assembly's, nothing is carried over.
        let transfer = self.settings.quasi_static_transfer && !self.subspace_step_applies();
        self.reassemble(transfer)?;
        Ok(true)
    }

    /// Re-assembles at the present speed and torques. With `transfer` the elastic state is
    /// carried over quasi-statically (the assembled terms jump); without, it is kept as it is
    /// (they have followed the moment).
    pub(super) fn reassemble(&mut self, transfer: bool) -> Result<(), SimError> {
        let t = self.state.time;
        let omega = self.state.carrier_speed;
        let (input_torque, load_torque) = self.torques_at(t);
        let point = OperatingPoint {
            input_speed: omega * self.sys.ratios.overall,
            input_torque,
            load_torque,
        };
        let sys = assemble(&self.gearbox, &self.config, &point)?;
        let flank_changed =
            loaded_flank(input_torque) != loaded_flank(self.state.assembled_input_torque);
        let contact = self.contact_states();
        let d = if !transfer {
            // The films have followed the moment; only the losses' split between the members
            // jumps to the new assembly's, and its static response is carried over. Not the
            // gap force's change where the loaded flank changes (the start of a reversal's
            // resolved stretch): the teeth stay where they are and cross the backlash.
            let mut d = self.core.displacement().clone();
            if self.config.losses {
                let mut change = ForceBasis::of(&sys).base - self.force_now(t, omega);
                if flank_changed {
                    if let Some(gap) = sys.gap_force() {
                        change -= gap;
                    }
                    if let Some(gap) = self.sys.gap_force() {
                        change += gap;
                    }
                }
                d += statics::elastic_deflection(&sys, &change)?;
            }
            d
        } else if flank_changed && self.resolved_now() {
            // The teeth stay where they are; only the rest (the bearings' re-oriented films)
            // is carried over quasi-statically, with the meshes of the old flank in both.
            let force = self.force_now(t, omega).clone();
            let old_static = statics::elastic_deflection(&self.sys, &force)?;
            let new_static = statics::elastic_deflection(&with_other_flanks_loaded(&sys), &force)?;
            self.core.displacement() + (new_static - old_static)
        } else {
            // Each system's static deflection under its own force at this instant: the same
            // torques and centrifugal force, its own gaps and its own loss torques (the new
            // system is assembled here, so its force is its base).
            let force = self.force_now(t, omega).clone();
            let new_force = ForceBasis::of(&sys).base;
            let old_static = statics::elastic_deflection(&self.sys, &force)?;
            let new_static = statics::elastic_deflection(&sys, &new_force)?;
            self.core.displacement() + (new_static - old_static)
        };
        let v = self.core.velocity().clone();
        // Everything that can fail before anything changes.
        let floor = self.speed_floor();
        let frequencies = if moved(omega, self.state.modal_speed, MODAL_REFRESH, floor) {
            Some(natural_frequencies(&sys)?)
        } else {
            None
        };
        // The transfer moves the shaft ends' elastic angles; that is not rotation of the shafts
        // (the step-mean speeds leave it out, docs/model.md §16.6).
        let phi = self.state.carrier_angle;
        let before = self
            .sys
            .shaft_angles(phi, self.core.displacement().as_slice());
        let after = sys.shaft_angles(phi, d.as_slice());
        for k in 0..2 {
            self.state.transfer_angles[k] += after[k] - before[k];
        }

        let s = &mut self.state;
        s.assembled_speed = omega;
        s.assembled_input_speed = point.input_speed;
        s.assembled_input_torque = input_torque;
        s.assembled_load_torque = load_torque;
        s.loss_speed = omega;
        s.loss_input_torque = input_torque;
        s.losses_renewed = false;
        s.reassemblies += 1;
        if let Some(f) = frequencies {
            s.natural_frequencies = f;
            s.modal_speed = omega;
        }
        let phi = s.carrier_angle;
        let impacts = self.core.impacts().to_vec();
        self.core = GeneralizedAlpha::new(linear_model(&sys), self.settings.rho_inf);
        self.propagator = None;
        self.forces = ForceBasis::of(&sys);
        self.axisymmetric = super::Reduced::wanted(&self.settings)
            .then(|| super::Reduced::of(&self.gearbox, &sys, self.core.model(), &self.forces))
            .flatten();
        self.margins = super::fidelity::margins(&self.gearbox, &sys);
        self.inertia = sys.rigid_body_inertia();
        self.sys = sys;
        let relative = self.relative_contact(&contact);
        self.core.set_contact_states(&relative, &impacts);
        self.core.set_excitation(self.resolved_now());
        self.apply_force(t, omega);
        self.core.set_state(&d, &v, phi, omega);
        Ok(())
    }

    /// The averaged model in the axisymmetric subspace keeps its reference assembly while the
    /// films follow the moment (`film_deviation`); the losses follow it too: their friction
    /// coefficients and film eccentricities are renewed at the present speed and input torque
    /// when these have moved from the loss model's point by the tolerances of a re-assembly
    /// (`Settings::speed_tolerance`, and `load_tolerance` relative to |T_D|), as the whole
    /// system's re-assembly renews them. Their split between the members stays the
    /// reference's. (Held at the reference's, the mesh friction coefficient of a run-up from
    /// 36 % to full torque — μ ∝ F^0.2 — was 20 % low: the speed 7e-4 and the output torque
    /// 0.2 % off the resolved model after 0.7 s.)
    fn maybe_renew_losses(&mut self) {
        if !self.config.losses || !self.subspace_step_applies() {
            return;
        }
        let (td, _) = self.torques_at(self.state.time);
        let s = &self.state;
        let torque_floor = 1e-2 * self.rated_input_torque();
        let outdated = moved(
            s.carrier_speed,
            s.loss_speed,
            self.settings.speed_tolerance,
            self.speed_floor(),
        ) || moved(
            td.abs(),
            s.loss_input_torque.abs(),
            self.settings.load_tolerance,
            torque_floor,
        );
        if outdated {
            self.state.loss_speed = self.state.carrier_speed;
            self.state.loss_input_torque = td;
            self.state.losses_renewed = true;
            self.renew_losses_at_state_point();
        }
    }

    /// The loss model at the state's loss point, where the losses were renewed since the
    /// assembly (else the assembly's own).
    pub(super) fn renew_losses_at_state_point(&mut self) {
        let s = &self.state;
        if !self.config.losses || !s.losses_renewed {
            return;
        }
        self.sys.losses = Some(crate::model::assembly::loss_model_at(
            &self.gearbox,
            &self.sys,
            s.loss_speed,
            s.loss_input_torque,
        ));
    }

    /// The rated input torque of the gearbox's rating [N·m].
    fn rated_input_torque(&self) -> f64 {
        let rating = self.gearbox.rating();
        let speed = kinematics::rpm_to_rad_s(rating.input_speed_rpm);
        kinematics::input_torque(rating.power, speed).abs()
    }
}
