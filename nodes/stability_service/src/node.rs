//! The ROS side of stability_service. Requests are answered one at a time (the concurrency limit),
//! each on a blocking thread so the node keeps spinning while a large batch runs.
use std::sync::Arc;

use fhrc_core::robot::RobotModel;
use fhrc_msgs::srv::{CheckStabilityRequest, CheckStabilityResponse};
use fhrc_ros::convert::BaxterArms;
use fhrc_ros::startup::{StartError, entity_error};
use fhrc_ros::{NodeArgs, RosNode, config, names, service};

use crate::check::StabilityService;
use crate::settings::Settings;

/// Runs the node until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "stability_service.yaml").as_deref(),
        &args.overrides,
    )?;
    settings
        .grip_limits
        .limits()
        .validate()
        .map_err(|e| entity_error("grip_limits", e))?;
    let model = RobotModel::baxter().map_err(|e| entity_error("the robot model", e))?;
    let arms = BaxterArms::new(&model).map_err(|e| entity_error("the arm chains", e))?;
    let service = Arc::new(StabilityService::new(arms, settings));
    let mut ros = RosNode::start(args, "stability_service")?;
    let log = ros.logger();
    let server = service::create_server::<CheckStabilityRequest, CheckStabilityResponse>(
        &mut ros.node,
        ros.mapping,
        names::CHECK_STABILITY,
    )?;
    log.info(&format!("ready: serving {}", names::CHECK_STABILITY));
    service::serve_blocking(&server, &service, &log, 1).await;
    log.info("shutting down");
    drop((server, log));
    ros.shutdown().await;
    Ok(())
}

impl service::BlockingService<CheckStabilityRequest, CheckStabilityResponse> for StabilityService {
    fn answer(&self, request: &CheckStabilityRequest) -> CheckStabilityResponse {
        StabilityService::answer(self, request)
    }

    fn internal_error(&self, reason: String) -> CheckStabilityResponse {
        CheckStabilityResponse {
            error_code: CheckStabilityResponse::ERROR_INTERNAL,
            message: format!("the check failed: {reason}"),
            ..Default::default()
        }
    }

    fn describe(&self, response: &CheckStabilityResponse) -> String {
        response.message.clone()
    }
}
