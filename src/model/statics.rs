//! Static solution at mean stiffness without errors (docs/model.md §8, §13 item 5).
//!
//! The rigid-body rotation is removed by the constraint (M r)ᵀ q = 0 with a Lagrange
//! multiplier (exact, §3.6); with balanced torques the multiplier, i.e. the unbalanced torque
//! the constraint must take, is zero.
//!
//! § and decision numbers without a document name refer to the theory manual, docs/model.md.

use super::assembly::{MeshKind, StageId, System};
use nalgebra::{DMatrix, DVector, Vector2};

#[derive(Debug, Clone, PartialEq)]
pub struct MeshForce {
    pub name: String,
    pub stage: StageId,
    pub kind: MeshKind,
    pub planet: usize,
    /// Transverse line-of-action force, both helices [N].
    pub force: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct BearingReaction {
    pub name: String,
    pub stage: StageId,
    pub planet: usize,
    /// Force of the planet on its pin, planet (ζ radial, η tangential) coordinates [N].
    pub force: Vector2<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StaticSolution {
    pub q: DVector<f64>,
    pub meshes: Vec<MeshForce>,
    pub bearings: Vec<BearingReaction>,
    /// Torque delivered into the carrier H by the pins and the f2–H sleeve [N·m].
    pub output_torque: f64,
    /// Torque into H through the differential planet pins [N·m].
    pub pin_torque: f64,
    /// Torque into H through the f2–H sleeve [N·m].
    pub sleeve_torque: f64,
    /// Unbalanced generalized torque taken by the rigid-body constraint (zero when balanced).
    pub constraint_torque: f64,
    /// max/mean of the planet mesh forces, per stage (differential, encased).
    pub load_sharing: [f64; 2],
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StaticError {
    #[error(
        "the mean stiffness matrix is singular beyond the rigid-body rotation: the gearbox is not supported"
    )]
    Singular,
    #[error(
        "the static solution is not finite: the loads (largest generalized force {0:e}) are beyond the model's range"
    )]
    Overflow(f64),
}

/// Solves K̄ q + M r λ = f subject to (M r)ᵀ q = 0: the elastic deflection under a generalized
/// force f and the generalized torque the constraint takes (zero when f is balanced).
fn constrained(sys: &System, f: &DVector<f64>) -> Result<(DVector<f64>, f64), StaticError> {
    let n = sys.dof();
    let mr = &sys.mass * &sys.rigid_body;
    let scale = sys.stiffness.diagonal().abs().max() / mr.abs().max();
    let mut a = DMatrix::zeros(n + 1, n + 1);
    a.view_mut((0, 0), (n, n)).copy_from(&sys.stiffness);
    for i in 0..n {
        a[(i, n)] = mr[i] * scale;
        a[(n, i)] = mr[i] * scale;
    }
    let mut rhs = DVector::zeros(n + 1);
    rhs.rows_mut(0, n).copy_from(f);
    let largest = f.amax();
    if !largest.is_finite() {
        return Err(StaticError::Overflow(largest));
    }
    let x = a.lu().solve(&rhs).ok_or(StaticError::Singular)?;
    if x.iter().any(|v| !v.is_finite()) {
        return Err(if largest > 1e12 {
            StaticError::Overflow(largest)
        } else {
            StaticError::Singular
        });
    }
    Ok((x.rows(0, n).into_owned(), x[n] * scale * mr.norm()))
}

/// Elastic static deflection at mean stiffness under a generalized force f (the gap force
/// `System::gap_force` included), M-orthogonal to the rigid-body rotation (the time
/// integrator's re-assemblies carry its change over).
pub fn elastic_deflection(sys: &System, f: &DVector<f64>) -> Result<DVector<f64>, StaticError> {
    Ok(constrained(sys, f)?.0)
}

/// Solves K̄ q = F subject to (M r)ᵀ q = 0.
/// The gap force (`System::gap_force`) holds the loaded flanks a gap away from q = 0: the coast
/// flank loaded, its static compression is wᵀq − backlash (§15.3).
pub fn solve(sys: &System) -> Result<StaticSolution, StaticError> {
    let (q, constraint_torque) = match sys.gap_force() {
        None => constrained(sys, &sys.force)?,
        Some(gap) => constrained(sys, &(&sys.force + gap))?,
    };

    let meshes: Vec<MeshForce> = sys
        .meshes
        .iter()
        .map(|m| MeshForce {
            name: m.name.clone(),
            stage: m.stage,
            kind: m.kind,
            planet: m.planet,
            force: m.report_scale() * m.k0 * (m.w.dot(&q) - m.gap),
        })
        .collect();
    // At rest: the bearing force K Δ (System::bearing_force with zero velocity).
    let at_rest = vec![0.0; q.len()];
    let bearings: Vec<BearingReaction> = sys
        .planet_bearings
        .iter()
        .enumerate()
        .map(|(i, b)| BearingReaction {
            name: b.name.clone(),
            stage: b.stage,
            planet: b.planet,
            force: sys.bearing_force(i, q.as_slice(), &at_rest),
        })
        .collect();

    let r_c = sys.geometry[0].centre_distance;
    let pin_torque: f64 = bearings
        .iter()
        .filter(|b| b.stage == StageId::Differential)
        .map(|b| r_c * b.force.y)
        .sum();
    let sleeve_torque = sys.coupling("f2-H").torque(&q);
    let forces: Vec<f64> = meshes.iter().map(|m| m.force).collect();
    let load_sharing = StageId::ALL.map(|stage| sys.load_sharing(&forces, stage));
    Ok(StaticSolution {
        q,
        meshes,
        bearings,
        output_torque: pin_torque
            + sleeve_torque
            + sys.loss_torque_on_carrier(sys.speeds.carrier, sys.operating_point.input_torque),
        pin_torque,
        sleeve_torque,
        constraint_torque,
        load_sharing,
    })
}
