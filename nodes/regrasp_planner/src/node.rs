//! The ROS side of regrasp_planner. Requests are answered one at a time, each on a blocking
//! thread so the node keeps spinning while it searches.
use std::sync::Arc;

use fhrc_msgs::srv::{PlanRegraspRequest, PlanRegraspResponse};
use fhrc_ros::startup::{NodeLog, StartError, shutdown_signal};
use fhrc_ros::{NodeArgs, RosNode, config, names, service};
use ros2_client::Server;

use crate::regrasp::RegraspService;
use crate::settings::Settings;

/// Runs the node until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "regrasp_planner.yaml").as_deref(),
        &args.overrides,
    )?;
    let service = Arc::new(RegraspService::new(settings)?);
    let mut ros = RosNode::start(args, "regrasp_planner")?;
    let log = ros.logger();
    let server = service::create_server::<PlanRegraspRequest, PlanRegraspResponse>(
        &mut ros.node,
        ros.mapping,
        names::PLAN_REGRASP,
    )?;
    log.info(&format!("ready: serving {}", names::PLAN_REGRASP));
    serve(&server, &service, &log).await;
    log.info("shutting down");
    drop((server, log));
    ros.shutdown().await;
    Ok(())
}

async fn serve(
    server: &Server<PlanRegraspRequest, PlanRegraspResponse>,
    service: &Arc<RegraspService>,
    log: &NodeLog,
) {
    let shutdown = shutdown_signal();
    tokio::pin!(shutdown);
    loop {
        tokio::select! {
            () = &mut shutdown => return,
            request = server.async_receive_request() => match request {
                Ok((id, request)) => {
                    let response = answer(service, request).await;
                    log.info(&response.message);
                    if let Err(e) = server.async_send_response(id, response).await {
                        log.warn(&format!("could not answer: {e:?}"));
                    }
                }
                Err(e) => log.warn(&format!("dropped a request that could not be read: {e:?}")),
            },
        }
    }
}

async fn answer(service: &Arc<RegraspService>, request: PlanRegraspRequest) -> PlanRegraspResponse {
    let service = Arc::clone(service);
    tokio::task::spawn_blocking(move || service.answer(&request))
        .await
        .unwrap_or_else(|e| PlanRegraspResponse {
            error_code: PlanRegraspResponse::ERROR_INTERNAL,
            message: format!("the planner failed: {e}"),
            ..Default::default()
        })
}
