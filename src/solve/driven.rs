//! A driven, measured time integration: the torques of a [`Drive`] applied chunk by chunk
//! (schedule rows exactly, a propeller law from the output speed averaged over each control
//! interval), each chunk one communication step of [`super::cosim`] (the FMU's), the mesh forces
//! measured over a Hann window. One recipe for `edgt simulate` and the time-integrated studies.

use super::cosim::Stepper;
use super::drive::Drive;
use super::integrator::{SimError, StepView};
use super::metrics::{Accumulator, HannWindow, MeshStats};

/// What a driven run measured.
#[derive(Debug, Clone)]
pub struct Measured {
    /// Mesh-force statistics over the window (deviations against the static force at each
    /// sample's input torque).
    pub stats: Vec<MeshStats>,
    /// Whether any mesh force crossed to the unloaded flank at any step of the run.
    pub contact_loss: bool,
    /// Lowest and highest instantaneous input-shaft speed over the run [rad/s].
    pub input_speed_range: [f64; 2],
}

/// Integrates the stepper's simulator from its present time to `t_end` under `drive`, measuring over `window`;
/// `on_step` sees every internal step (histories). On divergence the error carries its time
/// and `on_step` has seen every step before it.
pub fn run(
    stepper: &mut Stepper,
    drive: &Drive,
    t_end: f64,
    window: HannWindow,
    mut on_step: impl FnMut(&StepView),
) -> Result<Measured, SimError> {
    run_while(stepper, drive, t_end, window, |v| {
        on_step(v);
        true
    })
}

/// Like [`run`], `on_step` deciding after every internal step whether to go on (false: the run
/// stops there with [`SimError::Interrupted`]).
pub fn run_while(
    stepper: &mut Stepper,
    drive: &Drive,
    t_end: f64,
    window: HannWindow,
    mut on_step: impl FnMut(&StepView) -> bool,
) -> Result<Measured, SimError> {
    let sim = stepper.sim();
    let mut acc = Accumulator::new(sim.system());
    let mut contact_loss = false;
    let mut speed_range = [f64::INFINITY, f64::NEG_INFINITY];
    let mut t = sim.time();
    let mut omega_out = {
        let sys = sim.system();
        sys.shaft_speeds(sim.carrier_speed(), sim.velocity().as_slice())[1]
    };
    loop {
        let end = drive.chunk_end(t, t_end);
        let ([td, tl], [rd, rl]) = drive.base(t);
        stepper
            .sim_mut()
            .set_torque_ramps(td, tl + drive.propeller_torque(omega_out), rd, rl)?;
        stepper.step_while(end - t, None, |v| {
            if let Some(w) = window.weight(v.time) {
                acc.add_at(v.mesh_forces, w, v.input_torque);
            }
            let w = v
                .system
                .shaft_speeds(v.carrier_speed, v.velocity.as_slice())[0];
            speed_range = [speed_range[0].min(w), speed_range[1].max(w)];
            on_step(v)
        })?;
        contact_loss |= stepper.record.contact_loss;
        if end >= t_end {
            break;
        }
        // The propeller sees the output speed averaged over the control interval.
        omega_out = stepper.angle_increments[1] / (end - t);
        t = end;
    }
    Ok(Measured {
        stats: acc.finish(stepper.sim().system()),
        contact_loss,
        input_speed_range: speed_range,
    })
}
