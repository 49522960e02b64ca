//! The propulsion partners (`crate::propulsion`) as FMUs on the gearbox's FMI layer: the same
//! binary, state machine, checks, logging and FMU states, with a model side of their own. An
//! FMU is a partner when its resources hold `partner.toml` (`kind = "engine"`, `"propeller"` or
//! `"hull"`); its variables, modelDescription.xml and GUID come from here.

#![forbid(unsafe_code)]

mod describe;
mod slave;
mod table;

pub use describe::{describe, variable_names, variables};
pub use slave::PartnerSlave;
pub use table::{
    DEFAULT_MAX_INTERNAL_STEPS, MAX_SHIP_SPEED, MAX_THRUST, PartnerRole, Variable,
    engine_max_torque,
};

use super::MODEL_IDENTIFIER;
use super::core::osp::{Port, PortKind};
use crate::propulsion::propeller::PropellerParams;
use crate::propulsion::wageningen::BSeries;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The file in an FMU's resources that makes it a partner.
pub const PARTNER_FILE: &str = "partner.toml";

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    Engine,
    Propeller,
    Hull,
}

/// One value per partner kind, built on first use (`PerKind::new()` in a static).
pub(super) struct PerKind<T>([std::sync::OnceLock<T>; 3]);

impl<T> PerKind<T> {
    pub(super) const fn new() -> PerKind<T> {
        PerKind([
            std::sync::OnceLock::new(),
            std::sync::OnceLock::new(),
            std::sync::OnceLock::new(),
        ])
    }

    /// The value of `kind`, built by `build` the first time.
    pub(super) fn get(&self, kind: Kind, build: impl FnOnce() -> T) -> &T {
        let i = Kind::ALL
            .iter()
            .position(|&k| k == kind)
            .expect("one of ALL");
        self.0[i].get_or_init(build)
    }
}

impl Kind {
    pub const ALL: [Kind; 3] = [Kind::Engine, Kind::Propeller, Kind::Hull];

    pub fn model_identifier(self) -> &'static str {
        match self {
            Kind::Engine => "Engine",
            Kind::Propeller => "Propeller",
            Kind::Hull => "Hull",
        }
    }

    /// The text of `resources/partner.toml`.
    pub fn resource_text(self) -> String {
        format!(
            "# Propulsion partner of the {MODEL_IDENTIFIER} FMU: which model this binary runs.\nkind = \"{}\"\n",
            self.key()
        )
    }

    fn key(self) -> &'static str {
        match self {
            Kind::Engine => "engine",
            Kind::Propeller => "propeller",
            Kind::Hull => "hull",
        }
    }

    pub fn summary(self) -> &'static str {
        match self {
            Kind::Engine => {
                "Four-stroke high-speed marine diesel with reversing gear: PI speed governor (anti-windup), smoke/torque limiter, \
                 friction braking with the fuel cut, fuel-rack lag, starter, a reversing clutch that waits in neutral \
                 until the shaft has slowed; a torque source on the shaft (1 MW at 3000 r/min by default)."
            }
            Kind::Propeller => {
                "Fixed-pitch Wageningen B-series propeller behind a hull: open-water KT/KQ polynomials \
                 (Oosterveld and van Oossanen 1975), wake fraction, thrust deduction, relative rotative \
                 efficiency, bilinear four-quadrant extension, immersion factor."
            }
            Kind::Hull => {
                "Ship in surge: (m + m_a) dV/dt = T(1 - t) - c V|V|, resistance through a design point."
            }
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PartnerFile {
    kind: Kind,
}

/// Why the partner of an FMU's resources cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum PartnerLoadError {
    #[error("{} is not valid: {source}", PARTNER_FILE)]
    Invalid {
        #[source]
        source: toml::de::Error,
    },
}

/// Parses `partner.toml` text.
pub fn parse_kind(text: &str) -> Result<Kind, PartnerLoadError> {
    toml::from_str::<PartnerFile>(text)
        .map(|f| f.kind)
        .map_err(|source| PartnerLoadError::Invalid { source })
}

const RATED_POWER: f64 = 1.0e6;
const RATED_SPEED: f64 = 3000.0 * PI / 30.0;
/// Braking torque of the motored engine, fraction of the rated torque: a friction mean
/// effective pressure of 1.5–2 bar against 20–25 bar brake mean effective pressure at rating
/// (docs/model.md A.1).
const FRICTION_TORQUE: f64 = 0.08;
/// Reversing speed, fraction of the rated speed: about a high-speed diesel's idle speed, where
/// marine reversing gears are shifted (docs/model.md A.1).
const REVERSING_SPEED_FRACTION: f64 = 0.25;
/// Neutral time of a reversal [s]: the engine runs down to idle before the other clutch
/// engages (docs/model.md A.1).
const REVERSING_DELAY: f64 = 2.0;
/// The overall ratio of the reference gearbox: the partners are sized for it (the propeller's
/// design speed is the rated input speed over it).
pub fn reference_ratio() -> f64 {
    crate::model::kinematics::Ratios::new(&crate::model::Gearbox::reference()).overall
}

/// Design point of the default propeller and hull: the B4-55 at P/D 0.9, D = 2.2 m, absorbs
/// the rated 1 MW at 3000/i r/min; the hull's resistance there is T(1 − t) at that ship speed.
fn propeller_defaults() -> PropellerParams {
    PropellerParams {
        diameter: 2.2,
        series: BSeries {
            pitch_ratio: 0.9,
            blade_area_ratio: 0.55,
            blades: 4.0,
        },
        wake_fraction: 0.2,
        thrust_deduction: 0.15,
        relative_rotative_efficiency: 1.0,
        water_density: 1025.0,
        astern_thrust: 0.65,
        astern_torque: 0.7,
    }
}

/// (ship speed, hull thrust) where the default propeller absorbs the rated torque at the rated
/// propeller speed.
pub fn design_point() -> (f64, f64) {
    let p = propeller_defaults();
    let omega = RATED_SPEED / reference_ratio();
    let torque = RATED_POWER / omega;
    let (mut lo, mut hi) = (0.0, 30.0);
    for _ in 0..80 {
        let v = 0.5 * (lo + hi);
        // More ship speed, less torque.
        if p.forces(omega, v, 1.0).torque > torque {
            lo = v;
        } else {
            hi = v;
        }
    }
    let v = 0.5 * (lo + hi);
    (v, p.forces(omega, v, 1.0).hull_thrust)
}

/// The ports of a propulsion partner.
pub fn ports(kind: Kind) -> &'static [Port] {
    const ENGINE: [Port; 1] = [Port {
        kind: PortKind::Angular,
        name: "shaft",
        effort: "torque",
        flow: "shaft_speed",
    }];
    const PROPELLER: [Port; 2] = [
        Port {
            kind: PortKind::Angular,
            name: "shaft",
            effort: "torque",
            flow: "shaft_speed",
        },
        Port {
            kind: PortKind::Linear,
            name: "thrust",
            effort: "hull_thrust",
            flow: "ship_speed",
        },
    ];
    const HULL: [Port; 1] = [Port {
        kind: PortKind::Linear,
        name: "propulsion",
        effort: "thrust",
        flow: "ship_speed",
    }];
    match kind {
        Kind::Engine => &ENGINE,
        Kind::Propeller => &PROPELLER,
        Kind::Hull => &HULL,
    }
}
