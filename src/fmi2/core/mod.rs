//! Generic FMI 2.0 Co-Simulation, for any model behind the `Model` trait and without a pointer:
//! `instance` (the state machine applied, the one place where outcomes become statuses,
//! fmi2Instantiate's checks, FMU states), `state_machine` (one mask per call), `logging`
//! (categories as data, the host), `model` (the trait a model side implements, the checks every
//! model makes), `variable` (the variable type, rows, ranges, units), `description` and `xml`
//! (what every modelDescription.xml shares, through a typed writer), `fmustate` (FMU states in
//! memory and serialized), `states` (the handles handed out), `uri` (the resource location),
//! `osp` (OSP-IS interface descriptions).

#![forbid(unsafe_code)]

pub mod description;
pub mod fmustate;
pub mod instance;
pub mod logging;
pub mod model;
pub mod osp;
pub mod state_machine;
pub mod states;
pub mod uri;
pub mod variable;
pub mod xml;
