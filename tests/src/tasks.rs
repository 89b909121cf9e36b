//! Task messages the system tests and experiments publish.
use fhrc_msgs::geometry_msgs::{Point, Pose, Quaternion};
use fhrc_msgs::msg::{ForcefulOperation, ForcefulTask, ObjectDescription};

/// A 0.6 x 0.4 x 0.02 m foam board.
pub fn board() -> ObjectDescription {
    ObjectDescription {
        name: "board".into(),
        shape: ObjectDescription::SHAPE_BOX,
        dimensions: vec![0.6, 0.4, 0.02],
        mass: 0.5,
        friction: 0.5,
        ..Default::default()
    }
}

/// An operation of `kind` on the board's top surface at (x, y), tool +z into the board.
pub fn on_top(kind: u8, name: &str, x: f64, y: f64) -> ForcefulOperation {
    ForcefulOperation {
        r#type: kind,
        name: name.into(),
        pose: Pose {
            position: Point { x, y, z: 0.01 },
            orientation: Quaternion {
                x: 1.0,
                y: 0.0,
                z: 0.0,
                w: 0.0,
            },
        },
        use_default_model: true,
        ..Default::default()
    }
}

/// A valid one-hole drilling task.
pub fn drilling_task(id: &str) -> ForcefulTask {
    let hole = on_top(ForcefulOperation::TYPE_DRILLING, "hole", 0.1, 0.05);
    ForcefulTask {
        id: id.into(),
        description: "one hole".into(),
        object: board(),
        operations: vec![hole],
        ..Default::default()
    }
}

/// Twenty punctures on a circle of radius 0.1 m.
pub fn puncture_circle(id: &str) -> ForcefulTask {
    let operations = (0..20)
        .map(|k| {
            let angle = std::f64::consts::TAU * f64::from(k) / 20.0;
            on_top(
                ForcefulOperation::TYPE_PUNCTURING,
                &format!("p{k}"),
                0.1 * angle.cos(),
                0.1 * angle.sin(),
            )
        })
        .collect();
    ForcefulTask {
        id: id.into(),
        object: board(),
        operations,
        ..Default::default()
    }
}
