//! `modes` and `matrices`: natural frequencies, damped roots and mode classes; the assembled
//! system.

use super::{
    Design, Failure, ModelOptions, OperatingPointReport, PerStage, Report, fixed, operating_point,
    prepare, to_json,
};
use crate::model::{System, modes};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::fmt::Write;

/// `edgt modes`: the modal analysis of a design at an operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct ModesRequest {
    pub design: Design,
    pub model: ModelOptions,
}

/// `edgt matrices`: the assembled system of a design at an operating point.
#[derive(Debug, Clone, PartialEq)]
pub struct MatricesRequest {
    pub design: Design,
    pub model: ModelOptions,
}

/// A matrix as its rows.
fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

fn vec(v: &DVector<f64>) -> Vec<f64> {
    v.iter().copied().collect()
}

/// The assembled system: what `matrices --json` prints (SI units, the DOF order of `dof_names`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MatricesReport {
    pub dof: usize,
    pub dof_names: Vec<String>,
    pub dof_units: Vec<&'static str>,
    /// Mass, damping, gyroscopic and mean stiffness matrices, by rows.
    #[serde(rename = "M")]
    pub mass: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    pub damping: Vec<Vec<f64>>,
    #[serde(rename = "G")]
    pub gyroscopic: Vec<Vec<f64>>,
    #[serde(rename = "K")]
    pub stiffness: Vec<Vec<f64>>,
    /// The static load vector and the rigid-body mode.
    #[serde(rename = "F")]
    pub force: Vec<f64>,
    pub rigid_body: Vec<f64>,
    pub meshes: Vec<MeshMatrices>,
    pub static_mesh_force: PerStage<f64>,
    pub operating_point: OperatingPointReport,
    pub conventions: &'static str,
    pub notes: Vec<String>,
}

/// One mesh of the assembled system: its direction vector, stiffness series and excitation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshMatrices {
    pub name: String,
    pub stage: &'static str,
    pub kind: &'static str,
    pub planet: usize,
    pub w: Vec<f64>,
    pub k0: f64,
    pub fourier_a: Vec<f64>,
    pub fourier_b: Vec<f64>,
    pub phase: f64,
    pub frequency_hz: f64,
    pub error_amplitude: f64,
    pub error_phase: f64,
    pub damping: f64,
    pub cos_base_helix: f64,
    pub flank: f64,
    pub static_force: f64,
}

/// The modal analysis: what `modes --json` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesReport {
    pub dof: usize,
    pub dof_names: Vec<String>,
    /// Undamped natural frequencies (M, mean K), sorted [Hz], with arg(ω²) and the shapes.
    pub frequencies_hz: Vec<f64>,
    pub arg_omega2_deg: Vec<f64>,
    pub mode_shapes: Vec<Vec<f64>>,
    pub mode_classes: Vec<ClassReport>,
    /// Every damped root, and apart by kind.
    pub damped: Vec<DampedRootReport>,
    pub damped_oscillatory: Vec<OscillatoryRoot>,
    pub damped_overdamped: Vec<OverdampedRoot>,
    pub rigid_body_roots: usize,
    pub unstable: bool,
    pub max_relative_growth: f64,
    pub gyroscopic: bool,
    pub operating_point: OperatingPointReport,
    /// The system's notes (the text's notes add the instability).
    pub notes: Vec<String>,
}

/// A member's share of a mode's kinetic energy.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Dominant {
    pub member: String,
    pub share: f64,
}

/// A mode's class and its dominant members.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClassReport {
    pub class: &'static str,
    pub dominant: Vec<Dominant>,
}

fn dominant(c: &modes::ModeClass) -> Vec<Dominant> {
    c.dominant
        .iter()
        .map(|(member, share)| Dominant {
            member: member.clone(),
            share: *share,
        })
        .collect()
}

/// A damped root λ: damped and natural frequency [Hz], damping ratio, λ itself [1/s].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DampedRootReport {
    pub frequency_hz: f64,
    pub natural_frequency_hz: f64,
    pub damping_ratio: f64,
    pub real: f64,
    pub imag: f64,
}

/// An oscillatory damped root with its shape's class.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OscillatoryRoot {
    pub frequency_hz: f64,
    pub natural_frequency_hz: f64,
    pub damping_ratio: f64,
    pub class: &'static str,
    pub dominant: Vec<Dominant>,
}

/// An overdamped (real) root: |λ|/2π [Hz] and λ [1/s].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OverdampedRoot {
    pub natural_frequency_hz: f64,
    pub real: f64,
}

/// The modal analysis as a report rendered as text and JSON.
pub fn modes(a: &ModesRequest) -> Result<Report, Failure> {
    let (report, text, notes) = modes_report(a)?;
    Ok(Report {
        text,
        json: to_json(&report),
        notes,
        status: 0,
    })
}

/// The modal analysis as a typed report, its text rendering and its notes.
pub fn modes_report(a: &ModesRequest) -> Result<(ModesReport, String, Vec<String>), Failure> {
    let p = prepare(&a.design, &a.model)?;
    let s = &p.system;
    let an = modes::analyse(s)?;
    let freqs: Vec<f64> = an.undamped.iter().map(|m| m.frequency_hz).collect();
    let damped: Vec<DampedRootReport> = an
        .damped
        .iter()
        .map(|r| DampedRootReport {
            frequency_hz: r.frequency_hz,
            natural_frequency_hz: r.natural_frequency_hz,
            damping_ratio: r.damping_ratio,
            real: r.eigenvalue.re,
            imag: r.eigenvalue.im,
        })
        .collect();
    let classes: Vec<modes::ModeClass> = an
        .undamped
        .iter()
        .map(|m| modes::classify(s, &m.shape, m.frequency_hz))
        .collect();
    // Damped roots apart by kind, each list sorted by the value it prints; the oscillatory ones
    // with their shapes' classes.
    let oscillatory = modes::damped_modes(s, &an)?;
    let rigid_root = |r: &modes::DampedRoot| r.natural_frequency_hz <= modes::RIGID_ROOT_HZ;
    let mut overdamped: Vec<&modes::DampedRoot> = an
        .damped
        .iter()
        .filter(|r| !modes::is_oscillatory(r) && !rigid_root(r))
        .collect();
    overdamped.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    let rigid = an.damped.iter().filter(|r| rigid_root(r)).count();
    let mut text = String::new();
    writeln!(
        text,
        "{} DOF; undamped natural frequencies [Hz] (M, mean K), sorted; class from the kinetic energy \
         (rotational / translational: central members; planet: only planets move):",
        s.dof()
    )
    .unwrap();
    for (k, (m, c)) in an.undamped.iter().zip(&classes).enumerate() {
        let dominant: Vec<String> = c
            .dominant
            .iter()
            .map(|(name, share)| format!("{name} {:.0} %", 100.0 * share))
            .collect();
        writeln!(
            text,
            "  {:>3} {:>12}  arg(w^2) {:>8} deg  {:<13} {}",
            k + 1,
            fixed(m.frequency_hz, 3),
            fixed(m.arg_omega2_deg, 3),
            c.class,
            dominant.join(", ")
        )
        .unwrap();
    }
    writeln!(
        text,
        "damped oscillatory roots (C, G, cross-coupled bearings), sorted by damped frequency; class \
         from the kinetic energy of the damped shape:\n  \
         damped [Hz]  natural [Hz]  damping ratio  class"
    )
    .unwrap();
    for m in &oscillatory {
        let r = &m.root;
        writeln!(
            text,
            "  {:>11} {:>13} {:>14}  {}",
            fixed(r.frequency_hz, 3),
            fixed(r.natural_frequency_hz, 3),
            fixed(r.damping_ratio, 5),
            m.class.class
        )
        .unwrap();
    }
    writeln!(
        text,
        "overdamped (real) roots: {}; |lambda|/2pi [Hz]: {}",
        overdamped.len(),
        overdamped
            .iter()
            .map(|r| fixed(r.natural_frequency_hz, 3))
            .collect::<Vec<_>>()
            .join(", ")
    )
    .unwrap();
    if rigid > 0 {
        writeln!(text, "rigid-body roots (lambda = 0): {rigid}").unwrap();
    }
    writeln!(text, "unstable: {}", an.unstable).unwrap();
    let mut notes = s.notes.clone();
    if an.unstable {
        notes.push(format!(
            "unstable: an eigenvalue has Re(lambda) = {:.3e} |lambda| > {:.0e} |lambda|",
            an.max_relative_growth,
            modes::INSTABILITY_THRESHOLD
        ));
    }
    let report = ModesReport {
        dof: s.dof(),
        dof_names: s.layout.names.clone(),
        frequencies_hz: freqs,
        arg_omega2_deg: an.undamped.iter().map(|m| m.arg_omega2_deg).collect(),
        mode_shapes: an
            .undamped
            .iter()
            .map(|m| m.shape.iter().copied().collect())
            .collect(),
        mode_classes: classes
            .iter()
            .map(|c| ClassReport {
                class: c.class,
                dominant: dominant(c),
            })
            .collect(),
        damped,
        damped_oscillatory: oscillatory
            .iter()
            .map(|m| OscillatoryRoot {
                frequency_hz: m.root.frequency_hz,
                natural_frequency_hz: m.root.natural_frequency_hz,
                damping_ratio: m.root.damping_ratio,
                class: m.class.class,
                dominant: dominant(&m.class),
            })
            .collect(),
        damped_overdamped: overdamped
            .iter()
            .map(|r| OverdampedRoot {
                natural_frequency_hz: r.natural_frequency_hz,
                real: r.eigenvalue.re,
            })
            .collect(),
        rigid_body_roots: rigid,
        unstable: an.unstable,
        max_relative_growth: an.max_relative_growth,
        gyroscopic: s.config.gyroscopic,
        operating_point: operating_point(&p),
        notes: s.notes.clone(),
    };
    Ok((report, text, notes))
}

pub fn matrices(a: &MatricesRequest) -> Result<Report, Failure> {
    let p = prepare(&a.design, &a.model)?;
    let s = &p.system;
    let meshes = s
        .meshes
        .iter()
        .map(|m| MeshMatrices {
            name: m.name.clone(),
            stage: m.stage.as_str(),
            kind: m.kind.as_str(),
            planet: m.planet,
            w: vec(&m.w),
            k0: m.k0,
            fourier_a: m.series.a.clone(),
            fourier_b: m.series.b.clone(),
            phase: m.phase,
            frequency_hz: m.frequency_hz,
            error_amplitude: m.error_amplitude,
            error_phase: m.error_phase,
            damping: m.damping,
            cos_base_helix: m.cos_base_helix,
            flank: m.flank,
            static_force: m.static_force,
        })
        .collect();
    let text = format!(
        "{} DOF, {} meshes; use --json for the matrices\n{}\n",
        s.dof(),
        s.meshes.len(),
        System::conventions()
    );
    let report = MatricesReport {
        dof: s.dof(),
        dof_names: s.layout.names.clone(),
        dof_units: s.layout.units.clone(),
        mass: rows(&s.mass),
        damping: rows(&s.damping),
        gyroscopic: rows(&s.gyroscopic),
        stiffness: rows(&s.stiffness),
        force: vec(&s.force),
        rigid_body: vec(&s.rigid_body),
        meshes,
        static_mesh_force: PerStage::of(s.static_mesh_force),
        operating_point: operating_point(&p),
        conventions: System::conventions(),
        notes: s.notes.clone(),
    };
    Ok(Report {
        text,
        json: to_json(&report),
        notes: report.notes,
        status: 0,
    })
}
