//! The losses' report: the `power_loss_*` and `efficiency` keys of `static`, `steady` and
//! `simulate` (docs/model.md §20).

use crate::model::losses::LossPowers;
use crate::model::{StageId, System};
use crate::solve::cosim::PowerMeans;
use serde::Serialize;

/// Loss powers [W] and efficiency [-]; the breakdown at an operating point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LossReport {
    pub power_loss_differential: f64,
    pub power_loss_encased: f64,
    pub power_loss_total: f64,
    pub efficiency: f64,
    /// Each loss [W]: the mesh friction and the planet bearings of each stage, the carrier
    /// bearing and the no-load loss (at an operating point; left out of time means).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub power_loss_breakdown: Option<LossPowers>,
}

impl LossReport {
    /// From the mean powers of a run.
    pub fn of_means(m: &PowerMeans) -> LossReport {
        LossReport {
            power_loss_differential: m.loss_stages[0],
            power_loss_encased: m.loss_stages[1],
            power_loss_total: m.loss_total,
            efficiency: m.efficiency(),
            power_loss_breakdown: None,
        }
    }

    /// At the assembled operating point of `sys`: the losses at its speed and input torque,
    /// the input power T_D·ω_in and the output power T_L·Ω.
    pub fn at(sys: &System) -> LossReport {
        let op = &sys.operating_point;
        let omega = sys.speeds.carrier;
        let powers = sys
            .losses
            .as_ref()
            .map_or(LossPowers::default(), |l| l.powers(omega, op.input_torque));
        let means = PowerMeans {
            input: op.input_torque * op.input_speed,
            output: op.load_torque * omega,
            loss_stages: StageId::ALL.map(|s| powers.stage(s)),
            loss_total: powers.total(),
        };
        LossReport {
            power_loss_breakdown: Some(powers),
            ..LossReport::of_means(&means)
        }
    }

    /// One line for the text reports.
    pub fn line(&self) -> String {
        format!(
            "power loss: differential stage {:.1} W, encased stage {:.1} W, total {:.1} W; efficiency {:.5}",
            self.power_loss_differential,
            self.power_loss_encased,
            self.power_loss_total,
            self.efficiency
        )
    }
}
