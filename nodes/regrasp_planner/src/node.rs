//! The ROS side of regrasp_planner. Requests are answered `workers` at a time (one per core by
//! default), each on a blocking thread so the node keeps spinning while it searches.
use std::sync::Arc;

use fhrc_msgs::srv::{PlanRegraspRequest, PlanRegraspResponse};
use fhrc_ros::startup::StartError;
use fhrc_ros::{NodeArgs, RosNode, config, names, service};

use crate::regrasp::RegraspService;
use crate::settings::Settings;

/// Runs the node until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "regrasp_planner.yaml").as_deref(),
        &args.overrides,
    )?;
    let workers = service::workers_or_cores(settings.workers);
    let service = Arc::new(RegraspService::new(settings)?);
    let mut ros = RosNode::start(args, "regrasp_planner")?;
    let log = ros.logger();
    let server = service::create_server::<PlanRegraspRequest, PlanRegraspResponse>(
        &mut ros.node,
        ros.mapping,
        names::PLAN_REGRASP,
    )?;
    log.info(&format!(
        "ready: serving {} ({workers} at once)",
        names::PLAN_REGRASP
    ));
    service::serve_blocking(&server, &service, &log, workers).await;
    log.info("shutting down");
    drop((server, log));
    ros.shutdown().await;
    Ok(())
}

impl service::BlockingService<PlanRegraspRequest, PlanRegraspResponse> for RegraspService {
    fn answer(&self, request: &PlanRegraspRequest) -> PlanRegraspResponse {
        RegraspService::answer(self, request)
    }

    fn internal_error(&self, reason: String) -> PlanRegraspResponse {
        PlanRegraspResponse {
            error_code: PlanRegraspResponse::ERROR_INTERNAL,
            message: format!("the planner failed: {reason}"),
            ..Default::default()
        }
    }

    fn describe(&self, response: &PlanRegraspResponse) -> String {
        response.message.clone()
    }
}
