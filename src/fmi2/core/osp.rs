//! OSP Interface Specification (OSP-IS 1.0) model descriptions, `<modelName>_OspModelDescription.xml`
//! beside each `.fmu`: the shafts (and the propeller's thrust) as mechanical ports, so OSP tools
//! (libcosim's `VariableGroupConnection`, kopl) connect the chain by meaning. A port pairs an
//! effort (torque, force) with a flow (speed) of opposite causality; a connection of two ports
//! sends each output to the other side's input.
//!
//! Schema: OspModelDescription-1.0.1.xsd of the Open Simulation Platform (namespace below);
//! units refer to the unit names of the FMU's modelDescription.xml.

#![forbid(unsafe_code)]

use super::xml::{Document, Tag};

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

/// The file name OSP tools look for beside `<modelName>.fmu`.
pub fn file_name(model_name: &str) -> String {
    format!("{model_name}_OspModelDescription.xml")
}

/// The OspModelDescription text of a model with these ports. The schema orders the groups by
/// type: linear ports before angular ones.
pub fn render(ports: &[Port]) -> String {
    let mut x = Document::new();
    x.open(
        Tag::new("OspModelDescription")
            .attr("xmlns", NAMESPACE)
            .attr("version", "1.0"),
    );
    x.open(Tag::new("VariableGroups"));
    let mut ordered: Vec<&Port> = ports.iter().collect();
    ordered.sort_by_key(|p| p.kind == PortKind::Angular);
    for p in ordered {
        let element = match p.kind {
            PortKind::Angular => "AngularMechanicalPort",
            PortKind::Linear => "LinearMechanicalPort",
        };
        let (effort_name, flow_name) = p.group_names();
        x.open(Tag::new(element).attr("name", p.name));
        for ((tag, _, unit), group, variable) in [
            (p.effort_group(), effort_name, p.effort),
            (p.flow_group(), flow_name, p.flow),
        ] {
            x.open(Tag::new(tag).attr("name", &group));
            x.empty(
                Tag::new("Variable")
                    .attr("ref", variable)
                    .attr("unit", unit),
            );
            x.close();
        }
        x.close();
    }
    x.finish()
}

/// Group names must be unique in a model's file (libcosim looks nested groups up by name).
pub fn group_names_are_unique(ports: &[Port]) -> bool {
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
    names.len() == n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ports_come_first() {
        let ports = [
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
        let x = render(&ports);
        assert!(x.find("LinearMechanicalPort").unwrap() < x.find("AngularMechanicalPort").unwrap());
        assert!(group_names_are_unique(&ports));
    }
}
