# A task task_intake must reject: the drilling model's axis force is NaN.
# Written as a whole fhrc_msgs/ForcefulTask (the YAML `ros2 topic pub` takes).
description: a drilling task with a NaN force
object:
  name: board
  shape: 0                      # SHAPE_BOX
  dimensions: [0.6, 0.4, 0.02]
  mass: 0.5
  friction: 0.5
operations:
  - type: 1                     # TYPE_DRILLING
    name: hole
    pose:
      position: {x: 0.1, y: 0.05, z: 0.01}
      orientation: {x: 1.0, y: 0.0, z: 0.0, w: 0.0}
    use_default_model: false
    model: {fz: .nan, fx: 6.0, fy: 6.0, tz: 0.0, n_primitives: 4}
