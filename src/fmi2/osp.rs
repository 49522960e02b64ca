//! OSP Interface Specification (OSP-IS 1.0) model descriptions, `<modelName>_OspModelDescription.xml`
//! beside each `.fmu`: the shafts (and the propeller's thrust) as mechanical ports, so OSP tools
//! (libcosim's `VariableGroupConnection`, kopl) connect the chain by meaning. A port pairs an
//! effort (torque, force) with a flow (speed) of opposite causality; a connection of two ports
//! sends each output to the other side's input.
//!
//! Schema: OspModelDescription-1.0.1.xsd of the Open Simulation Platform (namespace below);
//! units refer to the unit names of the FMU's modelDescription.xml.

#![forbid(unsafe_code)]

use super::description::escape;
use super::partner::Kind;
use std::fmt::Write as _;

pub const NAMESPACE: &str = "https://open-simulation-platform.com/OspModelDescription/1.0.1";

/// The two variable kinds of a port: an effort and a flow, each one FMU variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PortKind {
    /// Torque [N.m] and angular velocity [rad/s].
    Angular,
    /// Force [N] and linear velocity [m/s].
    Linear,
}

/// One mechanical port: its group name and the FMU variables behind effort and flow. The
/// nested groups are named `<port>_torque`/`<port>_force` and `<port>_speed` (unique in the
/// file, as libcosim looks nested groups up by name).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Port {
    pub kind: PortKind,
    pub name: &'static str,
    pub effort: &'static str,
    pub flow: &'static str,
}

impl Port {
    fn effort_group(&self) -> (&'static str, &'static str, &'static str) {
        match self.kind {
            PortKind::Angular => ("Torque", "torque", "N.m"),
            PortKind::Linear => ("Force", "force", "N"),
        }
    }

    fn flow_group(&self) -> (&'static str, &'static str, &'static str) {
        match self.kind {
            PortKind::Angular => ("AngularVelocity", "speed", "rad/s"),
            PortKind::Linear => ("LinearVelocity", "speed", "m/s"),
        }
    }

    /// The names of the nested groups (effort, flow).
    pub fn group_names(&self) -> (String, String) {
        (
            format!("{}_{}", self.name, self.effort_group().1),
            format!("{}_{}", self.name, self.flow_group().1),
        )
    }
}

/// The gearbox: torques in, step-mean speeds out (the connections the coupling section of the
/// README recommends).
pub const GEARBOX_PORTS: [Port; 2] = [
    Port {
        kind: PortKind::Angular,
        name: "input_shaft",
        effort: "input_torque",
        flow: "input_speed_mean",
    },
    Port {
        kind: PortKind::Angular,
        name: "output_shaft",
        effort: "load_torque",
        flow: "output_speed_mean",
    },
];

/// The ports of a propulsion partner.
pub fn partner_ports(kind: Kind) -> &'static [Port] {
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

/// The file name OSP tools look for beside `<modelName>.fmu`.
pub fn file_name(model_name: &str) -> String {
    format!("{model_name}_OspModelDescription.xml")
}

/// The OspModelDescription text of a model with these ports. The schema orders the groups by
/// type: linear ports before angular ones.
pub fn render(ports: &[Port]) -> String {
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<OspModelDescription xmlns=\"{NAMESPACE}\" version=\"1.0\">"
    );
    x.push_str("  <VariableGroups>\n");
    let mut ordered: Vec<&Port> = ports.iter().collect();
    ordered.sort_by_key(|p| p.kind == PortKind::Angular);
    for p in ordered {
        let element = match p.kind {
            PortKind::Angular => "AngularMechanicalPort",
            PortKind::Linear => "LinearMechanicalPort",
        };
        let (effort_name, flow_name) = p.group_names();
        let _ = writeln!(x, "    <{element} name=\"{}\">", escape(p.name));
        for ((tag, _, unit), group, variable) in [
            (p.effort_group(), effort_name, p.effort),
            (p.flow_group(), flow_name, p.flow),
        ] {
            let _ = writeln!(
                x,
                "      <{tag} name=\"{}\">\n        <Variable ref=\"{}\" unit=\"{unit}\"/>\n      </{tag}>",
                escape(&group),
                escape(variable)
            );
        }
        let _ = writeln!(x, "    </{element}>");
    }
    x.push_str("  </VariableGroups>\n</OspModelDescription>\n");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ports_come_first_and_group_names_are_unique_per_model() {
        let x = render(partner_ports(Kind::Propeller));
        assert!(x.find("LinearMechanicalPort").unwrap() < x.find("AngularMechanicalPort").unwrap());
        let models = Kind::ALL.map(partner_ports);
        for ports in models.iter().copied().chain([&GEARBOX_PORTS[..]]) {
            let mut names: Vec<String> = ports
                .iter()
                .flat_map(|p| {
                    let (a, b) = p.group_names();
                    [a, b, p.name.to_string()]
                })
                .collect();
            let n = names.len();
            names.sort();
            names.dedup();
            assert_eq!(names.len(), n, "{names:?}");
        }
    }
}
