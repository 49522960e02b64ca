//! Command-line options (the contract scripts and tests depend on).

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "edgt",
    version,
    about = "Encased differential gear train with journal-bearing planets: bearings, statics, modes, matrices",
    long_about = "Lumped-parameter dynamics of a marine encased differential gear train (19 + 3(N+M) DOF).\n\
                  Units: speeds in r/min, power in kW on the command line; everything else SI \
                  (m, kg, N, N·m, Pa·s, rad). Mesh forces are transverse line-of-action forces of both \
                  helices [N]. Add --json for one JSON object on stdout."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Short-bearing oil-film coefficients: dimensionless (--eps) or dimensional (geometry, speed, load)
    Bearing(BearingArgs),
    /// Static solution at mean stiffness: mesh forces, bearing reactions, torques, load sharing
    Static(StaticArgs),
    /// Natural frequencies and mode shapes (undamped, mean stiffness) and damped eigenvalues
    Modes(ModelArgs),
    /// The assembled system: M, C, G, K, every mesh in low-rank form, static forces, conventions
    Matrices(ModelArgs),
    /// Periodic steady state by harmonic balance (Fourier series): RMS and dynamic deviation of every mesh force
    Steady(SteadyArgs),
    /// Time integration (generalized-alpha) from the static state: mesh-force summary and time histories
    Simulate(SimulateArgs),
    /// Package the FMI 2.0 Co-Simulation FMU <model identifier>.fmu (or, with --description-only, its modelDescription.xml)
    Package(PackageArgs),
    /// Parameter study over a speed range (studies/*.toml): tidy CSV and a four-panel PNG/SVG per study
    Study(StudyArgs),
    /// Campbell (interference) diagram: damped natural frequencies over input speed (modes followed by shape) against the mesh-frequency lines, with the crossings
    Campbell(CampbellArgs),
    /// ISO 6336 rating of one external gear pair (pair file: both gears, rack, load, K factors, allowables)
    Rate(RateArgs),
}

impl Command {
    pub fn json(&self) -> bool {
        match self {
            Command::Bearing(a) => a.json,
            Command::Static(a) => a.model.json,
            Command::Modes(a) | Command::Matrices(a) => a.json,
            Command::Steady(a) => a.model.json,
            Command::Simulate(a) => a.model.json,
            Command::Package(a) => a.json,
            Command::Study(a) => a.json,
            Command::Campbell(a) => a.json,
            Command::Rate(a) => a.json,
        }
    }
}

#[derive(Args, Debug)]
pub struct BearingArgs {
    /// Eccentricity ratio ε (0 < ε < 1): prints the dimensionless K*, D* of docs/model.md §7.3
    #[arg(long, value_name = "E", conflicts_with_all = ["diameter", "width", "clearance_ratio", "viscosity", "speed", "load"])]
    pub eps: Option<f64>,
    /// Journal diameter d [m]
    #[arg(long, value_name = "M", requires_all = ["width", "clearance_ratio", "viscosity", "speed", "load"])]
    pub diameter: Option<f64>,
    /// Bearing width B [m]
    #[arg(long, value_name = "M")]
    pub width: Option<f64>,
    /// Clearance-to-radius ratio ψ as a fraction (0.001 = 1 per mille)
    #[arg(long, value_name = "PSI")]
    pub clearance_ratio: Option<f64>,
    /// Oil dynamic viscosity μ [Pa·s]
    #[arg(long, value_name = "PA_S")]
    pub viscosity: Option<f64>,
    /// Journal speed relative to the bush [r/min] (negative: clockwise, coefficients mirrored)
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Static bearing load W [N]
    #[arg(long, value_name = "N")]
    pub load: Option<f64>,
    /// Print one JSON object on stdout
    #[arg(long)]
    pub json: bool,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum SupportArg {
    Journal,
    Spring,
}

#[derive(Args, Debug)]
pub struct RateArgs {
    /// Gear-pair file (TOML, SI units), e.g. examples/rating/iso-tr-6336-30-example-1.toml
    #[arg(long, value_name = "FILE")]
    pub pair: PathBuf,
    /// Print one JSON object on stdout
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct CampbellArgs {
    /// Gearbox parameter file (TOML, SI units); the built-in reference gearbox when the default path is absent
    #[arg(long, value_name = "FILE", default_value = DEFAULT_CONFIG)]
    pub config: PathBuf,
    /// Input speeds FROM:TO:STEP [r/min], e.g. 300:3000:25
    #[arg(long, value_name = "FROM:TO:STEP", default_value = "500:6000:25")]
    pub speeds: String,
    /// Transmitted power [kW] (the bearing loads, hence the film stiffness) [default: the file's rating.power]
    #[arg(long, value_name = "KW")]
    pub power: Option<f64>,
    /// Planet bearings of both stages [default: the gearbox file's model.planet_support]
    #[arg(long, value_enum)]
    pub bearing: Option<SupportArg>,
    /// Harmonic orders of each mesh frequency drawn and crossed (1 = the mesh frequency)
    #[arg(long, value_name = "N", default_value_t = 3)]
    pub orders: usize,
    /// Override a parameter (repeatable)
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<String>,
    /// Write campbell.csv, campbell.png and campbell.svg into DIR
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print one JSON object on stdout
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct StaticArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Also list every value the model derived instead of reading it (masses, inertias and mesh stiffnesses left out of the file), with how
    #[arg(long)]
    pub explain: bool,
}

/// Options shared by every model command.
#[derive(Args, Debug)]
pub struct ModelArgs {
    /// Gearbox parameter file (TOML, SI units); the built-in reference gearbox when the default path is absent
    #[arg(long, value_name = "FILE", default_value = DEFAULT_CONFIG)]
    pub config: PathBuf,
    /// Input (sun s1) speed [r/min] (simulate: also 0, from rest, and negative, astern) [default: the gearbox file's rating.input_speed_rpm, 3000 when absent]
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Transmitted power [kW]; input torque = P/ω, load torque = ratio × input torque [default: the gearbox file's rating.power, 1000 kW when absent]
    #[arg(long, value_name = "KW", allow_negative_numbers = true)]
    pub power: Option<f64>,
    /// Planet bearings of both stages: oil-film journal bearings or isotropic springs (model.planet_spring_stiffness) [default: the gearbox file's model.planet_support, journal when absent]
    #[arg(long, value_enum)]
    pub bearing: Option<SupportArg>,
    /// Carrier bearing: journal bearing or isotropic spring (model.carrier_spring_stiffness, for symmetry checks)
    #[arg(long = "carrier-bearing", value_enum, default_value_t = SupportArg::Journal)]
    pub carrier_bearing: SupportArg,
    /// Include the Coriolis and centripetal terms of the carrier frame (docs/model.md §3.5)
    #[arg(long)]
    pub gyroscopic: bool,
    /// Shaft-line inertia on the input shaft (engine, flywheel, coupling) [kg·m²], attached rigidly to the sun s1
    #[arg(
        long,
        value_name = "KG_M2",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub input_inertia: f64,
    /// Shaft-line inertia on the output shaft (propeller, entrained water, shafting) [kg·m²], attached rigidly to the carrier H
    #[arg(
        long,
        value_name = "KG_M2",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub output_inertia: f64,
    /// Override a parameter: --set differential.planet_bearing.eccentricity=0.55 (repeatable)
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<String>,
    /// Print one JSON object on stdout
    #[arg(long)]
    pub json: bool,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum DeviationArg {
    /// sqrt(mean(((F - Fs)/Fs)^2)) over the planets and samples of a mesh group
    Rms,
    /// mean(|F - Fs|/Fs)
    MeanAbs,
    /// sqrt(mean((F - Fs)^2)) [N], not normalised
    Absolute,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum SpeedModeArg {
    /// The input speed is held (constant power P at speed n, the paper's setting)
    Prescribed,
    /// The rigid-body rotation follows the input and load torques
    Free,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum MeshModelArg {
    /// Time-varying mesh stiffness and transmission error, resolved by the step rule
    Resolved,
    /// Mean mesh stiffness, no mesh-frequency excitation, exact 1 ms steps; the summary's
    /// mesh-force statistics from the harmonic balance at the final operating point
    Averaged,
}

#[derive(Args, Debug)]
pub struct SteadyArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Retained response orders P,Q of the two mesh frequencies (box |p| <= P, |q| <= Q)
    #[arg(long, value_name = "P,Q", default_value = "8,8")]
    pub harmonics: String,
    /// Definition of the dynamic deviation S_e, S_i
    #[arg(long, value_enum, default_value_t = DeviationArg::Rms)]
    pub deviation: DeviationArg,
}

#[derive(Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Simulated time [s]; the run covers [0, duration]
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub duration: f64,
    /// Start of the summary window [s] (default: ten times the slowest decay time, at most half the duration)
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub settle: Option<f64>,
    /// Integrator steps per period of the resolved frequency (highest retained mesh harmonic, or the highest
    /// natural frequency up to 4x that)
    #[arg(long, value_name = "N", default_value_t = 16)]
    pub steps_per_period: usize,
    /// High-frequency spectral radius of generalized-alpha (1 = trapezoidal rule)
    #[arg(long, value_name = "R", default_value_t = 0.9)]
    pub rho_inf: f64,
    /// Prescribed (held) or free input speed
    #[arg(long, value_enum, default_value_t = SpeedModeArg::Prescribed)]
    pub speed_mode: SpeedModeArg,
    /// Mesh fidelity: resolved (default) or averaged (system level, much faster)
    #[arg(long, value_enum, default_value_t = MeshModelArg::Resolved)]
    pub mesh_model: MeshModelArg,
    /// Definition of the dynamic deviation S_e, S_i
    #[arg(long, value_enum, default_value_t = DeviationArg::Rms)]
    pub deviation: DeviationArg,
    /// Write the time histories (header row, SI units) to this CSV file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Interval between CSV rows [s] (default: every integrator step)
    #[arg(long, value_name = "S")]
    pub csv_interval: Option<f64>,
    /// Constant torque on the input sun s1 [N·m] (default: --power at --speed)
    #[arg(
        long,
        value_name = "NM",
        allow_negative_numbers = true,
        conflicts_with = "schedule"
    )]
    pub input_torque: Option<f64>,
    /// Constant load torque on the output carrier [N·m] (default: ratio × input torque, balanced)
    #[arg(
        long,
        value_name = "NM",
        allow_negative_numbers = true,
        conflicts_with = "schedule"
    )]
    pub load_torque: Option<f64>,
    /// Torque schedule: CSV with header time,input_torque,load_torque [s, N·m, N·m], linear between rows, held beyond
    #[arg(long, value_name = "FILE")]
    pub schedule: Option<PathBuf>,
    /// Propeller law added to the load torque: K·ω_out·|ω_out| [N·m·s²/rad²], ω_out averaged over the last control interval
    #[arg(
        long,
        value_name = "K",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub propeller: f64,
    /// Interval at which the propeller law is re-evaluated [s]
    #[arg(long, value_name = "S", default_value_t = 1e-4)]
    pub control_interval: f64,
    /// Free-speed mode: largest |input speed| [r/min] before the run counts as a runaway
    /// (default: three times the gearbox file's rated input speed, as the FMU's max_speed)
    #[arg(long, value_name = "RPM")]
    pub max_speed: Option<f64>,
}

/// The parameter file the commands read by default.
pub const DEFAULT_CONFIG: &str = "gearboxes/reference.toml";

#[derive(Args, Debug)]
pub struct PackageArgs {
    /// Gearbox parameter file (TOML, SI units), shipped as resources/gearbox.toml; the built-in reference gearbox when the default path is absent
    #[arg(long, value_name = "FILE", default_value = DEFAULT_CONFIG)]
    pub config: PathBuf,
    /// Directory to write <model identifier>.fmu (or modelDescription.xml) into
    #[arg(long, value_name = "DIR", default_value = ".")]
    pub out: PathBuf,
    /// Model identifier (a C identifier): the FMU's modelName, library and file name [default: EncasedDifferentialGearbox_<name> for a file with name = "<name>", EncasedDifferentialGearbox without]
    #[arg(long, value_name = "ID")]
    pub model_identifier: Option<String>,
    /// The built cdylib to ship as binaries/linux64/<model identifier>.so (default: libedgt.so next to this executable, e.g. target/release/libedgt.so)
    #[arg(long, value_name = "PATH")]
    pub library: Option<PathBuf>,
    /// Write only DIR/modelDescription.xml (no library needed)
    #[arg(long)]
    pub description_only: bool,
    /// Also write the propulsion partners Engine.fmu, Propeller.fmu and Hull.fmu (the same library; examples/propulsion)
    #[arg(long, conflicts_with = "description_only")]
    pub partners: bool,
    /// Print one JSON object on stdout
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct StudyArgs {
    /// Study file(s), TOML (schema: studies/README.md)
    #[arg(
        value_name = "FILE",
        required_unless_present = "all",
        conflicts_with = "all"
    )]
    pub files: Vec<PathBuf>,
    /// Run every shipped study (studies/*.toml)
    #[arg(long)]
    pub all: bool,
    /// Output folder for {study}.csv, {study}.png and {study}.svg (created if missing)
    #[arg(long, value_name = "DIR", default_value = "out/studies")]
    pub out: PathBuf,
    /// Worker threads (default: all cores); the results do not depend on it
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Print one JSON summary object on stdout
    #[arg(long)]
    pub json: bool,
}
