//! The ROS side of comfort_optimiser. Requests are answered one at a time, each on a blocking
//! thread so the node keeps spinning while it searches.
use std::sync::Arc;

use fhrc_msgs::srv::{OptimiseComfortRequest, OptimiseComfortResponse};
use fhrc_ros::startup::StartError;
use fhrc_ros::{NodeArgs, RosNode, config, names, service};

use crate::optimise::ComfortService;
use crate::settings::Settings;

/// Runs the node until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "comfort_optimiser.yaml").as_deref(),
        &args.overrides,
    )?;
    let service = Arc::new(ComfortService::new(settings)?);
    let mut ros = RosNode::start(args, "comfort_optimiser")?;
    let log = ros.logger();
    let server = service::create_server::<OptimiseComfortRequest, OptimiseComfortResponse>(
        &mut ros.node,
        ros.mapping,
        names::OPTIMISE_COMFORT,
    )?;
    log.info(&format!("ready: serving {}", names::OPTIMISE_COMFORT));
    service::serve_blocking(&server, &service, &log, 1).await;
    log.info("shutting down");
    drop((server, log));
    ros.shutdown().await;
    Ok(())
}

impl service::BlockingService<OptimiseComfortRequest, OptimiseComfortResponse> for ComfortService {
    fn answer(&self, request: &OptimiseComfortRequest) -> OptimiseComfortResponse {
        ComfortService::answer(self, request)
    }

    fn internal_error(&self, reason: String) -> OptimiseComfortResponse {
        OptimiseComfortResponse {
            error_code: OptimiseComfortResponse::ERROR_INTERNAL,
            message: format!("the optimisation failed: {reason}"),
            ..Default::default()
        }
    }

    fn describe(&self, response: &OptimiseComfortResponse) -> String {
        response.message.clone()
    }
}
