//! The page's API without ROS: drawings are checked, actions refused with reasons.
use std::sync::Arc;

use axum::body::Body;
use axum::http::{Request, StatusCode};
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

use super::{App, router};
use crate::settings::Settings;

fn app_with(settings: Settings) -> Arc<App> {
    Arc::new(App::new(
        settings,
        fhrc_core::task::OperationLibrary::thesis(),
        None,
    ))
}

fn app() -> Arc<App> {
    app_with(Settings::default())
}

async fn send(app: &Arc<App>, method: &str, path: &str, body: Value) -> (StatusCode, Value) {
    let request = Request::builder()
        .method(method)
        .uri(path)
        .header("content-type", "application/json")
        .body(Body::from(body.to_string()))
        .unwrap();
    let response = router(Arc::clone(app)).oneshot(request).await.unwrap();
    let status = response.status();
    let bytes = response.into_body().collect().await.unwrap().to_bytes();
    (
        status,
        serde_json::from_slice(&bytes).unwrap_or(Value::Null),
    )
}

fn circle_sketch(count: Value) -> Value {
    json!({"shapes": [{"kind": "circle", "centre": [0.0, 0.0], "radius": 0.12, "count": count}]})
}

#[tokio::test]
async fn page_and_assets_are_served() {
    let app = app();
    for (path, needle) in [
        ("/", "fhrc task console"),
        ("/console.js", "EventSource"),
        ("/console.css", "--accent"),
    ] {
        let request = Request::builder().uri(path).body(Body::empty()).unwrap();
        let response = router(Arc::clone(&app)).oneshot(request).await.unwrap();
        assert_eq!(response.status(), StatusCode::OK, "{path}");
        let bytes = response.into_body().collect().await.unwrap().to_bytes();
        assert!(String::from_utf8_lossy(&bytes).contains(needle), "{path}");
    }
}

#[tokio::test]
async fn preview_discretises_a_circle() {
    let (status, body) = send(&app(), "POST", "/api/preview", circle_sketch(json!(20))).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(body["operations"].as_array().unwrap().len(), 20);
    let first = &body["operations"][0];
    assert_eq!(first["kind"], "cutting");
    assert!((first["at"][0].as_f64().unwrap() - 0.12).abs() < 1e-9);
    assert!((first["direction"][1].as_f64().unwrap() - 1.0).abs() < 1e-9);
}

#[tokio::test]
async fn bad_shapes_are_refused_next_to_their_shape() {
    let sketch = json!({"shapes": [
        {"kind": "point", "tool": "drill", "at": [0.9, 0.0]},
        {"kind": "line", "from": [0.1, 0.1], "to": [0.1, 0.1]},
    ]});
    let (status, body) = send(&app(), "POST", "/api/preview", sketch.clone()).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(body["issues"][0]["shape"], 0);
    assert!(
        body["issues"][0]["message"]
            .as_str()
            .unwrap()
            .contains("off the board")
    );
    assert_eq!(body["issues"][1]["shape"], 1);
    let (status, body) = send(&app(), "POST", "/api/task", sketch).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(body["issues"].as_array().unwrap().len(), 2);
}

#[tokio::test]
async fn a_huge_task_is_refused_with_the_limit() {
    let (_, body) = send(&app(), "POST", "/api/preview", circle_sketch(json!(5000))).await;
    let message = body["issues"][0]["message"].as_str().unwrap();
    assert!(message.contains("more than the 200 allowed"), "{message}");
}

#[tokio::test]
async fn malformed_requests_get_a_clear_error() {
    let app = app();
    let (status, body) = send(&app, "POST", "/api/preview", json!({"shapes": 3})).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert!(
        body["error"]
            .as_str()
            .unwrap()
            .starts_with("malformed request")
    );
    let (status, body) = send(&app, "POST", "/api/operator", json!({"command": "jump"})).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    assert!(
        body["error"]
            .as_str()
            .unwrap()
            .contains("next, regrasp or abort")
    );
    let (status, _) = send(&app, "POST", "/api/execute", json!({"speed_scale": 3.0})).await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
}

#[tokio::test]
async fn planning_and_performing_need_a_task_and_a_plan() {
    let app = app();
    let (status, body) = send(&app, "POST", "/api/plan", json!({})).await;
    assert_eq!(status, StatusCode::CONFLICT);
    assert!(
        body["error"]
            .as_str()
            .unwrap()
            .contains("confirm a task first")
    );
    let (status, body) = send(&app, "POST", "/api/execute", json!({})).await;
    assert_eq!(status, StatusCode::CONFLICT);
    assert!(
        body["error"]
            .as_str()
            .unwrap()
            .contains("plan the task first")
    );
}

#[tokio::test]
async fn expert_models_are_checked_and_saved() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("operations.expert.yaml");
    let app = app_with(Settings {
        expert_models_file: file.clone(),
        ..Settings::default()
    });
    let bad = json!([{"kind": "cutting", "fz": -3.0, "fx": 4.0, "fy": 6.0, "tz": 0.0, "n_primitives": 4}]);
    let (status, body) = send(&app, "PUT", "/api/models", bad).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert!(body["error"].as_str().unwrap().contains("fz"));
    assert!(!file.exists());
    let good = json!([{"kind": "cutting", "fz": 50.0, "fx": 4.0, "fy": 6.0, "tz": 0.0, "n_primitives": 6}]);
    let (status, _) = send(&app, "PUT", "/api/models", good).await;
    assert_eq!(status, StatusCode::OK);
    let saved = std::fs::read_to_string(&file).unwrap();
    let library = fhrc_core::task::OperationLibrary::from_yaml_str(&saved).unwrap();
    let cutting = library
        .model(fhrc_core::task::OperationType::Cutting)
        .unwrap();
    assert_eq!((cutting.fz, cutting.n_primitives), (50.0, 6));
    let (_, models) = send(&app, "GET", "/api/models", Value::Null).await;
    assert_eq!(models[0]["fz"], 50.0);
}
