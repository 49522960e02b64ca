//! `bearing`: the short-bearing (Ocvirk) oil-film coefficients of docs/model.md §7.3.

use super::{Failure, Report, to_json};
use crate::model::bearing::{self, JournalBearing};
use crate::model::kinematics;
use crate::model::schema::number;
use nalgebra::Matrix2;
use serde::Serialize;
use std::fmt::Write;

fn fail(message: impl Into<String>) -> Failure {
    Failure {
        message: message.into(),
        status: 1,
    }
}

/// A 2×2 matrix by rows: [[uu, uv], [vu, vv]].
fn mat2(m: &Matrix2<f64>) -> [[f64; 2]; 2] {
    [[m[(0, 0)], m[(0, 1)]], [m[(1, 0)], m[(1, 1)]]]
}

const SCALING: &str =
    "k_ij = mu*omega*B^3/(psi^3*d^2)*K_ij [N/m], d_ij = mu*B^3/(psi^3*d^2)*D_ij [N s/m]";

/// The dimensionless coefficients at an eccentricity ratio: what `bearing --eps E --json`
/// prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DimensionlessReport {
    pub eps: f64,
    /// Stiffness K* and damping D* coefficients.
    #[serde(rename = "K")]
    pub stiffness: [[f64; 2]; 2],
    #[serde(rename = "D")]
    pub damping: [[f64; 2]; 2],
    /// The load function f(ε) and the attitude angle [deg].
    pub f: f64,
    pub attitude_deg: f64,
    pub frame: &'static str,
    pub scaling: &'static str,
}

/// The coefficients of a bearing under its load: what `bearing --json` prints with the
/// geometry, oil, speed and load.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DimensionalReport {
    /// The eccentricity ratio that carries the load, the attitude angle [deg] and the
    /// Sommerfeld number.
    pub eps: f64,
    pub attitude_deg: f64,
    pub sommerfeld: f64,
    /// Stiffness [N/m] and damping [N s/m] coefficients.
    #[serde(rename = "K")]
    pub stiffness: [[f64; 2]; 2],
    #[serde(rename = "D")]
    pub damping: [[f64; 2]; 2],
    pub journal_speed_rad_s: f64,
    pub frame: &'static str,
}

const BEARING_FRAME: &str = "u = index 0, perpendicular to the static load; v = index 1, along the load line \
(the oil-film force on the journal points to +v); rotation (sum of journal and bush surface speeds) positive from u \
to v; k_ij = -dF_i/dx_j, matrix rows i, columns j: [[uu, uv], [vu, vv]]";

fn finite_positive(name: &str, v: f64) -> Result<f64, Failure> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(fail(format!(
            "--{name} = {} is outside the allowed range: finite and > 0",
            number(v)
        )))
    }
}

/// `edgt bearing`: short-bearing oil-film coefficients, dimensionless (`eps`) or dimensional
/// (all of the geometry, the oil, the speed and the load).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BearingRequest {
    /// Eccentricity ratio ε (0 < ε < 1).
    pub eps: Option<f64>,
    /// Journal diameter d and bearing width B [m].
    pub diameter: Option<f64>,
    pub width: Option<f64>,
    /// Clearance-to-radius ratio ψ (a fraction).
    pub clearance_ratio: Option<f64>,
    /// Oil dynamic viscosity μ [Pa·s].
    pub viscosity: Option<f64>,
    /// Journal speed relative to the bush [r/min] (negative: clockwise).
    pub speed_rpm: Option<f64>,
    /// Static bearing load W [N].
    pub load: Option<f64>,
}

pub fn bearing(a: &BearingRequest) -> Result<Report, Failure> {
    let dimensional = [
        a.diameter,
        a.width,
        a.clearance_ratio,
        a.viscosity,
        a.speed_rpm,
        a.load,
    ];
    if a.eps.is_some() && dimensional.iter().any(Option::is_some) {
        return Err(fail(
            "give either --eps E, or all of --diameter --width --clearance-ratio --viscosity --speed --load",
        ));
    }
    if let Some(eps) = a.eps {
        let c = bearing::dimensionless(eps)?;
        let f = bearing::load_function(eps)?;
        let att = bearing::attitude_angle(eps)?.to_degrees();
        let mut text = String::new();
        writeln!(
            text,
            "eps = {eps}, f(eps) = {f:.6}, attitude = {att:.3} deg"
        )
        .unwrap();
        writeln!(
            text,
            "K* = [[{:.5}, {:.5}], [{:.5}, {:.5}]]",
            c.k[(0, 0)],
            c.k[(0, 1)],
            c.k[(1, 0)],
            c.k[(1, 1)]
        )
        .unwrap();
        writeln!(
            text,
            "D* = [[{:.5}, {:.5}], [{:.5}, {:.5}]]",
            c.d[(0, 0)],
            c.d[(0, 1)],
            c.d[(1, 0)],
            c.d[(1, 1)]
        )
        .unwrap();
        writeln!(text, "frame: {BEARING_FRAME}").unwrap();
        writeln!(
            text,
            "k_ij = mu*omega*B^3/(psi^3 d^2) K*_ij, d_ij = mu*B^3/(psi^3 d^2) D*_ij"
        )
        .unwrap();
        return Ok(Report {
            text,
            json: to_json(&DimensionlessReport {
                eps,
                stiffness: mat2(&c.k),
                damping: mat2(&c.d),
                f,
                attitude_deg: att,
                frame: BEARING_FRAME,
                scaling: SCALING,
            }),
            notes: vec![],
            status: 0,
        });
    }
    let (Some(d), Some(b), Some(psi), Some(mu), Some(rpm), Some(load)) = (
        a.diameter,
        a.width,
        a.clearance_ratio,
        a.viscosity,
        a.speed_rpm,
        a.load,
    ) else {
        return Err(fail(
            "give either --eps E, or all of --diameter --width --clearance-ratio --viscosity --speed --load",
        ));
    };
    let jb = JournalBearing {
        diameter: d,
        width: b,
        viscosity: mu,
        clearance_ratio: psi,
    };
    jb.validate()?;
    finite_positive("load", load)?;
    if !rpm.is_finite() || rpm == 0.0 {
        return Err(fail(format!(
            "--speed = {} is outside the allowed range: finite and non-zero",
            number(rpm)
        )));
    }
    let omega = kinematics::rpm_to_rad_s(rpm.abs());
    let eps = jb.eccentricity_for_load(load, omega, 1.0 - 1e-9)?;
    let mut c = jb.coefficients(eps, omega)?;
    let mut notes = vec![];
    if rpm < 0.0 {
        c = c.mirrored();
        notes.push("negative speed: clockwise rotation, cross-coupled terms mirrored".to_string());
    }
    let att = bearing::attitude_angle(eps)?.to_degrees();
    // Sommerfeld number from its definition S = μ N B d/(W ψ²), N in rev/s.
    let sommerfeld = mu * (rpm.abs() / 60.0) * b * d / (load * psi * psi);
    let mut text = String::new();
    writeln!(
        text,
        "eps = {eps:.6}, attitude = {att:.3} deg, Sommerfeld S = {sommerfeld:.6}"
    )
    .unwrap();
    writeln!(
        text,
        "K [N/m]   = [[{:.4e}, {:.4e}], [{:.4e}, {:.4e}]]",
        c.k[(0, 0)],
        c.k[(0, 1)],
        c.k[(1, 0)],
        c.k[(1, 1)]
    )
    .unwrap();
    writeln!(
        text,
        "D [N s/m] = [[{:.4e}, {:.4e}], [{:.4e}, {:.4e}]]",
        c.d[(0, 0)],
        c.d[(0, 1)],
        c.d[(1, 0)],
        c.d[(1, 1)]
    )
    .unwrap();
    writeln!(text, "frame: {BEARING_FRAME}").unwrap();
    Ok(Report {
        text,
        json: to_json(&DimensionalReport {
            eps,
            attitude_deg: att,
            sommerfeld,
            stiffness: mat2(&c.k),
            damping: mat2(&c.d),
            journal_speed_rad_s: omega,
            frame: BEARING_FRAME,
        }),
        notes,
        status: 0,
    })
}
