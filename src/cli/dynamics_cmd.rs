//! `steady` and `simulate`: their arguments as the application's requests.

use super::commands::{design, model_options};
use crate::app::{self, HistoryTarget};
use crate::cli::Failure;
use crate::cli::options::{DeviationArg, MeshModelArg, SimulateArgs, SpeedModeArg, SteadyArgs};
use crate::cli::output::Output;
use crate::solve::integrator::{MeshModel, SpeedMode};
use crate::solve::metrics::Deviation;

fn deviation(d: DeviationArg) -> Deviation {
    match d {
        DeviationArg::Rms => Deviation::Rms,
        DeviationArg::MeanAbs => Deviation::MeanAbs,
        DeviationArg::Absolute => Deviation::Absolute,
    }
}

/// `--harmonics P,Q`: integers P, Q >= 1.
fn parse_orders(text: &str) -> Result<(i64, i64), Failure> {
    let bad = || Failure {
        message: format!("--harmonics '{text}' is not of the form P,Q with integers P, Q >= 1"),
        status: 1,
    };
    let (p, q) = text.split_once(',').ok_or_else(bad)?;
    let p: usize = p.trim().parse().map_err(|_| bad())?;
    let q: usize = q.trim().parse().map_err(|_| bad())?;
    if p == 0 || q == 0 {
        return Err(bad());
    }
    Ok((p as i64, q as i64))
}

pub fn steady(a: &SteadyArgs) -> Result<Output, Failure> {
    let harmonics = parse_orders(&a.harmonics)?;
    app::steady(&app::SteadyRequest {
        design: design(&a.model.config, &a.model.set),
        model: model_options(&a.model),
        harmonics,
        deviation: deviation(a.deviation),
    })
}

pub fn simulate(a: &SimulateArgs) -> Result<Output, Failure> {
    let request = app::SimulateRequest {
        design: design(&a.model.config, &a.model.set),
        model: model_options(&a.model),
        duration: a.duration,
        settle: a.settle,
        steps_per_period: a.steps_per_period,
        rho_inf: a.rho_inf,
        speed_mode: match a.speed_mode {
            SpeedModeArg::Prescribed => SpeedMode::Prescribed,
            SpeedModeArg::Free => SpeedMode::Free,
        },
        mesh_model: match a.mesh_model {
            MeshModelArg::Resolved => MeshModel::Resolved,
            MeshModelArg::Averaged => MeshModel::Averaged,
        },
        deviation: deviation(a.deviation),
        history: a
            .csv
            .clone()
            .map_or(HistoryTarget::None, HistoryTarget::Csv),
        history_interval: a.csv_interval,
        input_torque: a.input_torque,
        load_torque: a.load_torque,
        schedule: a.schedule.clone(),
        propeller: a.propeller,
        control_interval: a.control_interval,
        max_speed_rpm: a.max_speed,
    };
    app::simulate(&request, None).map(|(report, _)| report)
}
