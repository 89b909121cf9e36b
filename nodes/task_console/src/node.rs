//! Start-up: settings, the operation models, the ROS side, the web server, shutdown.
use std::sync::Arc;
use std::time::Duration;

use fhrc_core::task::OperationLibrary;
use fhrc_ros::startup::{StartError, entity_error, shutdown_signal};
use fhrc_ros::{NodeArgs, RosNode, config};

use crate::ros::{Ros, listen};
use crate::settings::Settings;
use crate::web::{App, router};

/// Runs the console until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "task_console.yaml").as_deref(),
        &args.overrides,
    )?;
    let library = load_library(&settings)?;
    let address = format!("{}:{}", settings.bind_address, settings.port);
    let listener = tokio::net::TcpListener::bind(&address)
        .await
        .map_err(|e| entity_error(&format!("the web server on {address}"), e))?;
    let local = listener
        .local_addr()
        .map_err(|e| entity_error("the web server's address", e))?;
    let node = RosNode::start(args, "task_console")?;
    let (ros, inputs) = Ros::create(node)?;
    let ros = Arc::new(ros);
    let log = ros.log.clone();
    let period = Duration::from_secs_f64(settings.availability_period.max(0.05));
    let app = Arc::new(App::new(settings, library, Some(Arc::clone(&ros))));
    let listening = tokio::spawn(listen(
        inputs,
        app.console.clone(),
        Arc::clone(&ros),
        period,
    ));
    log.info(&format!("ready: open http://{local}/ in a web browser"));
    let served = axum::serve(listener, router(Arc::clone(&app)))
        .with_graceful_shutdown(shutdown_signal())
        .await;
    if let Err(e) = served {
        log.warn(&format!("the web server stopped: {e}"));
    }
    log.info("shutting down");
    listening.abort();
    let _ = listening.await;
    drop((app, log));
    match Arc::try_unwrap(ros) {
        Ok(ros) => ros.shutdown().await,
        Err(_) => tokio::time::sleep(Duration::from_millis(100)).await,
    }
    Ok(())
}

/// The expert file's models when it exists, else `operations_file`'s.
fn load_library(settings: &Settings) -> Result<OperationLibrary, StartError> {
    let expert = settings.resolved_expert_file();
    let library = if expert.is_file() {
        config::operation_library(&expert)
    } else {
        config::operation_library(&settings.operations_file)
    };
    library.map_err(|e| entity_error("the operation library", e))
}
