//! The command line's contracts: the model-core commands, the dynamics commands and the parameter
//! studies. One test binary; each file a module.

#[path = "../common/mod.rs"]
mod common;

mod cli;
mod cli_dynamics;
mod study;
