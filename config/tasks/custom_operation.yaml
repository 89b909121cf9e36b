# A whole fhrc_msgs/ForcefulTask, as `ros2 topic pub` takes it: one puncture with the library model
# and one custom operation (a sanding push) whose model must be given inline.
description: puncture, then sand
object:
  name: foam_board
  shape: 0                       # SHAPE_BOX: dimensions = [size_x, size_y, size_z]
  dimensions: [0.6, 0.4, 0.02]
  mass: 0.5
  centre_of_mass: {x: 0.0, y: 0.0, z: 0.0}
  friction: 0.5
operations:
  - type: 2                      # TYPE_PUNCTURING, tool +z into the board (180 deg about x)
    name: puncture
    pose:
      position: {x: -0.1, y: 0.05, z: 0.01}
      orientation: {x: 1.0, y: 0.0, z: 0.0, w: 0.0}
    use_default_model: true
  - type: 4                      # TYPE_CUSTOM
    name: sanding
    pose:
      position: {x: 0.1, y: -0.05, z: 0.01}
      orientation: {x: 1.0, y: 0.0, z: 0.0, w: 0.0}
    use_default_model: false
    model: {fz: 25.0, fx: 8.0, fy: 8.0, tz: 0.0, n_primitives: 6}
