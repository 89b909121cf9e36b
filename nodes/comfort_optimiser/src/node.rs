//! The ROS side of comfort_optimiser. Requests are answered one at a time, each on a blocking
//! thread so the node keeps spinning while it searches.
use std::sync::Arc;

use fhrc_msgs::srv::{OptimiseComfortRequest, OptimiseComfortResponse};
use fhrc_ros::startup::{NodeLog, StartError, shutdown_signal};
use fhrc_ros::{NodeArgs, RosNode, config, names, service};
use ros2_client::Server;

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
    serve(&server, &service, &log).await;
    log.info("shutting down");
    drop((server, log));
    ros.shutdown().await;
    Ok(())
}

async fn serve(
    server: &Server<OptimiseComfortRequest, OptimiseComfortResponse>,
    service: &Arc<ComfortService>,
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

async fn answer(
    service: &Arc<ComfortService>,
    request: OptimiseComfortRequest,
) -> OptimiseComfortResponse {
    let service = Arc::clone(service);
    tokio::task::spawn_blocking(move || service.answer(&request))
        .await
        .unwrap_or_else(|e| OptimiseComfortResponse {
            error_code: OptimiseComfortResponse::ERROR_INTERNAL,
            message: format!("the optimisation failed: {e}"),
            ..Default::default()
        })
}
