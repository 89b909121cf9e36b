# The person's body for comfort planning (thesis chapter 7, Fig. 7.2), for
# fhrc_core::comfort::HumanModelSettings; unknown keys are errors. Lengths are fractions of the
# person's height H, masses fractions of their body mass M, angles in degrees.
#
# Segments: Winter, Biomechanics and Motor Control of Human Movement (2009), Table 4.1 (Dempster's
# data): upper arm 0.186 H and 0.028 M with its centre of mass 0.436 of its length from the
# shoulder, forearm 0.146 H, 0.016 M, 0.430; hand 0.108 H, 0.006 M, 0.506; radii of gyration about
# the centre of mass 0.322, 0.303, 0.297 of the length. Shoulder height 0.818 H and shoulder
# (biacromial) width 0.259 H: Winter Fig. 4.1 (Drillis and Contini). The tool is gripped at the
# middle of the hand.
segments:
  shoulder_height: 0.818
  shoulder_width: 0.259
  upper_arm: {length: 0.186, mass: 0.028, com: 0.436, gyration: 0.322}
  forearm: {length: 0.146, mass: 0.016, com: 0.430, gyration: 0.303}
  hand: {length: 0.108, mass: 0.006, com: 0.506, gyration: 0.297}
  grip: 0.5
# Ranges of motion (AAOS, Norkin & White Table A.1; horizontal abduction and adduction from the
# arm pointing forward, the range of the RBDL strength curves), in arm joint order. Signs: positive
# = horizontal abduction, flexion (elevation), external rotation, elbow flexion, supination, wrist
# flexion, ulnar deviation.
range_of_motion:
  shoulder_plane: [-45, 130]
  shoulder_elevation: [-60, 180]
  shoulder_rotation: [-70, 90]
  elbow: [0, 150]
  forearm_rotation: [-80, 80]
  wrist_flexion: [-70, 80]
  wrist_deviation: [-20, 30]
# The hand moves along the operation force while applying it (thesis §7.2.2: a Jacobian-transpose
# motion towards the force); its speed sets qdot in the torque-velocity curves. m/s.
hand_speed: 0.05
# The tool held in a fixed grasp per operation type (thesis §7.1). The grip frame is at the middle of
# the hand: z from the wrist towards the fingers, x towards the thumb (the arm hanging, thumb
# forward), y = z x x. `tip` is the tool frame's origin in the grip frame (m), `z_axis` and `x_axis`
# its axes; the tool frame is the operation's frame (+z: the direction the tool pushes). A
# `symmetric` tool may be turned about its z axis in the hand (drill bits, awls, pegs). Masses kg.
# The cutter is held in a fist with the blade out of the little-finger side (tool +y, into the
# board) and pulled along the forearm towards the wrist (tool +z, the cutting direction); the drill
# is a pistol grip with the bit ahead of the fingers above the thumb; punch and peg are pushed
# with the palm along the hand.
tools:
  cutting: {name: cutter, mass: 0.2, tip: [-0.12, 0.0, 0.03], z_axis: [0.0, 0.0, -1.0], x_axis: [0.0, -1.0, 0.0], symmetric: false}
  drilling: {name: drill, mass: 1.5, tip: [0.08, 0.0, 0.22], z_axis: [0.0, 0.0, 1.0], x_axis: [1.0, 0.0, 0.0], symmetric: true}
  puncturing: {name: punch, mass: 0.2, tip: [0.0, 0.0, 0.14], z_axis: [0.0, 0.0, 1.0], x_axis: [1.0, 0.0, 0.0], symmetric: true}
  inserting: {name: peg, mass: 0.1, tip: [0.0, 0.0, 0.10], z_axis: [0.0, 0.0, 1.0], x_axis: [1.0, 0.0, 0.0], symmetric: true}
  custom: {name: tool, mass: 0.3, tip: [0.0, 0.0, 0.15], z_axis: [0.0, 0.0, 1.0], x_axis: [1.0, 0.0, 0.0], symmetric: true}
# Points on the person for the peripersonal-space metric (thesis Eq. 7.13; 64 by default): counts
# spread evenly along each segment of the body, in the body frame (x forward, y towards the
# person's left, z up from the floor, fractions of H). The working arm's points follow its joints:
# upper arm, forearm and hand.
body_points:
  working_arm: [8, 8, 4]
  segments:
    - {name: head, from: [0.0, 0.0, 0.87], to: [0.0, 0.0, 1.0], count: 4}
    - {name: trunk_centre, from: [0.0, 0.0, 0.53], to: [0.0, 0.0, 0.82], count: 8}
    - {name: trunk_left, from: [0.0, 0.09, 0.53], to: [0.0, 0.11, 0.80], count: 7}
    - {name: trunk_right, from: [0.0, -0.09, 0.53], to: [0.0, -0.11, 0.80], count: 7}
    - {name: leg_left, from: [0.0, 0.05, 0.50], to: [0.0, 0.05, 0.04], count: 7}
    - {name: leg_right, from: [0.0, -0.05, 0.50], to: [0.0, -0.05, 0.04], count: 7}
    - {name: other_arm, from: [0.0, 0.13, 0.80], to: [0.0, 0.14, 0.48], count: 8}
# Points on Baxter (56 by default): counts spread along each arm from the shoulder to the gripper
# tip through its link frames, and along the torso to the head.
robot_points:
  per_arm: 24
  torso: 8
# Feasibility of a posture: the person keeps this distance (m) from the robot's points and the
# held object, the hand and tool excepted for the object.
min_clearance: 0.05
