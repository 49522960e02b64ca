//! What `steady` (harmonic balance) and `simulate` (time integration) share: mesh summaries,
//! dynamic deviations, the contact-loss note and the stability check.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use super::Failure;
use crate::model::{System, modes};
use crate::solve::metrics::{self, Deviation, GROUPS, MeshStats};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// One mesh's force statistics [N] over a window (or a cycle).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshSummary {
    pub name: String,
    pub stage: &'static str,
    pub kind: &'static str,
    pub planet: usize,
    pub mean: f64,
    pub rms: f64,
    pub rms_dynamic: f64,
    pub max: f64,
    pub min: f64,
    pub static_force: f64,
}

pub fn mesh_summaries(stats: &[MeshStats]) -> Vec<MeshSummary> {
    stats
        .iter()
        .map(|s| MeshSummary {
            name: s.name.clone(),
            stage: s.stage.as_str(),
            kind: s.kind.as_str(),
            planet: s.planet,
            mean: s.mean,
            rms: s.rms,
            rms_dynamic: s.rms_dynamic,
            max: s.max,
            min: s.min,
            static_force: s.static_force,
        })
        .collect()
}

/// The dynamic deviation of every mesh group, by group key (`differential_external`, …).
pub fn deviations(stats: &[MeshStats], def: Deviation) -> BTreeMap<String, f64> {
    GROUPS
        .iter()
        .map(|&(stage, kind)| {
            (
                metrics::group_key(stage, kind),
                metrics::dynamic_deviation(stats, stage, kind, def),
            )
        })
        .collect()
}

pub fn summary_text(stats: &[MeshStats], def: Deviation) -> String {
    let mut text = String::new();
    writeln!(
        text,
        "{:<26} {:>11} {:>11} {:>11} {:>11} {:>11}",
        "mesh", "mean [N]", "rms [N]", "rms dyn [N]", "max [N]", "min [N]"
    )
    .unwrap();
    for s in stats {
        writeln!(
            text,
            "{:<26} {:>11.2} {:>11.2} {:>11.3} {:>11.2} {:>11.2}",
            s.name, s.mean, s.rms, s.rms_dynamic, s.max, s.min
        )
        .unwrap();
    }
    for (stage, kind) in GROUPS {
        writeln!(
            text,
            "dynamic deviation ({}) {}: {:.6}",
            def.as_str(),
            metrics::group_key(stage, kind),
            metrics::dynamic_deviation(stats, stage, kind, def)
        )
        .unwrap();
    }
    text
}

/// Whether a mesh force of a harmonic-balance steady state goes below zero (forward drive: the
/// loaded flank is the positive one); if so a note says that the linear steady state is outside
/// its validity (docs/model.md §0.1 decision 2, §15.3).
pub fn contact_loss(stats: &[MeshStats], notes: &mut Vec<String>) -> bool {
    let loss = stats.iter().any(|s| s.min < 0.0);
    contact_loss_note(loss, Separation::SteadyState, notes);
    loss
}

/// Where a contact loss was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Separation {
    /// In the time integration, which separates the teeth inside the backlash.
    Simulated,
    /// In a harmonic-balance steady state, which assumes contact.
    SteadyState,
    /// In the harmonic balance with tooth contact, which separates the teeth.
    ToothContact,
}

/// The note for a mesh leaving the flank the input torque loads.
pub fn contact_loss_note(loss: bool, found: Separation, notes: &mut Vec<String>) {
    if !loss {
        return;
    }
    notes.push(match found {
        Separation::Simulated => {
            "contact loss: a mesh left the flank the input torque loads — the \
             teeth separated inside the backlash (rattle, a reversal) and struck again; the \
             mesh-force statistics include the free flight and the impacts"
                .into()
        }
        Separation::ToothContact => {
            "contact loss: in the steady state the teeth separate inside the backlash and strike \
             again; the harmonic balance with tooth contact includes the free flight and the \
             impacts (its statistics are those of the contact solution)"
                .into()
        }
        Separation::SteadyState => {
            "contact loss: in the harmonic-balance steady state a mesh force \
             leaves the flank the input torque loads; the teeth would separate inside the \
             backlash, which the linear steady state does not model (the time integration, \
             `simulate`, does)"
                .into()
        }
    });
}

/// Averaged-system stability (damped roots at mean stiffness, decision 6).
pub fn stability(sys: &System) -> Result<modes::Stability, Failure> {
    Ok(modes::stability(sys)?)
}
