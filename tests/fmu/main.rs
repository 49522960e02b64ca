//! The FMU through its C interface: the fmi importer (packaging, the call sequences, outputs, FMU
//! states), in-process calls and the fuzzers, the model descriptions, the hardening against bad
//! input, the propulsion partners, the drivetrain and the averaged model through the FMU, the
//! packager's command line, a designer's own gearbox, self-containedness, the FMI Compliance
//! Checker and valgrind. One test binary; each file a module (the log capture keeps each test
//! thread's messages apart).

#[path = "../common/capture.rs"]
mod capture;
#[path = "../common/mod.rs"]
mod common;
#[path = "../importer/mod.rs"]
mod importer;
#[path = "../inprocess/mod.rs"]
mod inprocess;

mod compliance;
mod fmu_averaged;
mod fmu_cli;
mod fmu_description;
mod fmu_drivetrain;
mod fmu_fuzz;
mod fmu_hardening;
mod fmu_importer;
mod fmu_in_process;
mod fmu_partner_fuzz;
mod fmu_partners;
mod own_gearbox;
mod self_contained;
mod valgrind;
