//! The commands' arguments as the application's requests (`crate::app`), whose reports the
//! command line prints.

use crate::app::{self, Design, DesignSource, ModelOptions};
use crate::cli::Failure;
use crate::cli::options::{
    BearingArgs, CampbellArgs, DEFAULT_CONFIG, ModelArgs, RateArgs, StaticArgs, SupportArg,
};
use crate::cli::output::Output;
use crate::model::{CarrierSupport, PlanetSupport};

pub fn bearing(a: &BearingArgs) -> Result<Output, Failure> {
    app::bearing(&app::BearingRequest {
        eps: a.eps,
        diameter: a.diameter,
        width: a.width,
        clearance_ratio: a.clearance_ratio,
        viscosity: a.viscosity,
        speed_rpm: a.speed,
        load: a.load,
    })
}

pub fn rate(a: &RateArgs) -> Result<Output, Failure> {
    app::rate(&app::RateRequest {
        pair: a.pair.clone(),
    })
}

/// The design of `--config FILE` with its `--set` overrides: the built-in reference gearbox
/// when the default file is absent.
pub fn design(config: &std::path::Path, set: &[String]) -> Design {
    let source = if config.as_os_str() == DEFAULT_CONFIG && !config.exists() {
        DesignSource::Text(crate::model::params::REFERENCE_TOML.to_string())
    } else {
        DesignSource::File(config.to_path_buf())
    };
    Design {
        source,
        overrides: set.to_vec(),
    }
}

pub fn planet_support(s: SupportArg) -> PlanetSupport {
    match s {
        SupportArg::Journal => PlanetSupport::Journal,
        SupportArg::Spring => PlanetSupport::Spring,
    }
}

/// The operating point and model options of a model command.
pub fn model_options(a: &ModelArgs) -> ModelOptions {
    ModelOptions {
        speed_rpm: a.speed,
        power_kw: a.power,
        planet_support: a.bearing.map(planet_support),
        carrier_support: match a.carrier_bearing {
            SupportArg::Journal => CarrierSupport::Journal,
            SupportArg::Spring => CarrierSupport::Spring,
        },
        gyroscopic: a.gyroscopic,
        input_inertia: a.input_inertia,
        output_inertia: a.output_inertia,
    }
}

pub fn statics(args: &StaticArgs) -> Result<Output, Failure> {
    app::statics(&app::StaticsRequest {
        design: design(&args.model.config, &args.model.set),
        model: model_options(&args.model),
        explain: args.explain,
    })
}

pub fn modes(a: &ModelArgs) -> Result<Output, Failure> {
    app::modes(&app::ModesRequest {
        design: design(&a.config, &a.set),
        model: model_options(a),
    })
}

pub fn matrices(a: &ModelArgs) -> Result<Output, Failure> {
    app::matrices(&app::MatricesRequest {
        design: design(&a.config, &a.set),
        model: model_options(a),
    })
}

pub fn campbell(a: &CampbellArgs) -> Result<Output, Failure> {
    let speeds_rpm = app::speed_grid(&a.speeds)?;
    app::campbell(
        &app::CampbellRequest {
            design: design(&a.config, &a.set),
            speeds_rpm,
            power_kw: a.power,
            planet_support: a.bearing.map(planet_support),
            orders: a.orders,
            out: a.out.clone(),
        },
        None,
    )
}
