//! The `edgt` command line as a library: argument parsing into the application's requests
//! (`crate::app`), whose reports it prints, and one entry point [`invoke`] that the binary
//! (src/bin/edgt) calls (and Python's `edgt.run_cli`). Python builds the same requests from
//! keyword arguments, so the two give the same JSON for the same arguments.
//!
//! Every command prints text by default and one JSON object with `--json`; on failure with
//! `--json` it prints `{"error": "..."}` on stdout and exits non-zero.

mod commands;
mod dynamics_cmd;
pub mod options;
mod output;
mod package_cmd;
mod study_cmd;

pub use output::{Failure, Output};

use clap::Parser;
use options::{Cli, Command};
use std::ffi::OsString;

/// What one invocation gives: the exit status, what goes to stdout, the notes for stderr.
#[derive(Debug, Clone, PartialEq)]
pub struct Invocation {
    /// 0, 1 (invalid input or model error), 2 (bad arguments), 3 (unstable or diverged).
    pub status: u8,
    /// The command's JSON (`--json`): its result, or `{"error": ...}`; `None` without `--json`.
    pub json: Option<serde_json::Value>,
    /// The text rendering (what stdout gets without `--json`; with it the JSON is printed and
    /// this is kept for the Python API); help and version texts too.
    pub text: String,
    /// Notes (stderr), and the error message of a failure without `--json`.
    pub notes: Vec<String>,
    /// The failure's message, if the command failed.
    pub error: Option<String>,
}

/// Runs one command line (`args[0]` is the program name, as in `std::env::args_os`).
pub fn invoke<I, T>(args: I) -> Invocation
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let args: Vec<OsString> = args.into_iter().map(Into::into).collect();
    let json_requested = args.iter().skip(1).any(|a| a == "--json");
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                return Invocation {
                    status: 0,
                    json: None,
                    text: e.to_string(),
                    notes: vec![],
                    error: None,
                };
            }
            let text = e.to_string();
            let first = text.lines().next().unwrap_or("invalid arguments");
            let msg = first.trim_start_matches("error: ").to_string();
            // The whole message for `error` (the allowed values, the missing arguments), without
            // the usage lines; the JSON keeps its one-line form.
            let whole: String = text
                .trim_start_matches("error: ")
                .lines()
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .collect::<Vec<_>>()
                .join(" ");
            return Invocation {
                status: 2,
                json: json_requested.then(|| serde_json::json!({ "error": msg })),
                text: if json_requested { String::new() } else { text },
                notes: vec![],
                error: Some(whole),
            };
        }
    };
    let json = cli.command.json();
    let result = match &cli.command {
        Command::Bearing(args) => commands::bearing(args),
        Command::Static(args) => commands::statics(args),
        Command::Modes(args) => commands::modes(args),
        Command::Matrices(args) => commands::matrices(args),
        Command::Steady(args) => dynamics_cmd::steady(args),
        Command::Simulate(args) => dynamics_cmd::simulate(args),
        Command::Package(args) => package_cmd::package(args),
        Command::Study(args) => study_cmd::study(args),
        Command::Campbell(args) => commands::campbell(args),
        Command::Rate(args) => commands::rate(args),
    };
    match result {
        Ok(output) => Invocation {
            status: output.status,
            json: json.then_some(output.json),
            // Both renderings: the binary prints one, Python keeps both.
            text: output.text,
            notes: output.notes,
            error: None,
        },
        Err(f) => Invocation {
            status: f.status,
            json: json.then(|| serde_json::json!({ "error": f.message })),
            text: String::new(),
            notes: vec![],
            error: Some(f.message),
        },
    }
}
