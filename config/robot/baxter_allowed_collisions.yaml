# Self-collision pairs of urdf/baxter.urdf that the collision checker does not test.
# GENERATED, do not edit: cargo run --release -p fhrc_core --example generate_allowed_collisions
# (add -- --check to compare). Loaded by fhrc_core::robot::collision::AllowedCollisions.
#
# adjacent: joined by a joint, looking through links without collision geometry.
# default:  in collision in some samples and in one of default_configurations, poses the
#           real robot takes without self-contact (the primitives over-approximate there).
# always:   in collision in more than 95 % of 100000 random configurations (uniform within the
#           joint position limits, ChaCha8 seed 3).
# never:    in collision in none of them. A sampling estimate, not a proof: a pair colliding in
#           less than about 1 in 100000 configurations can be missed. Regenerate after any change
#           to the URDF's collision geometry or limits.
robot: baxter
sampling:
  samples: 100000
  seed: 3
  always_fraction: 0.95
default_configurations:
- name: zero
  joints: {}
- name: neutral
  joints:
    left_e0: 0.0
    left_e1: 0.75
    left_s0: 0.0
    left_s1: -0.55
    left_w0: 0.0
    left_w1: 1.26
    left_w2: 0.0
    right_e0: 0.0
    right_e1: 0.75
    right_s0: 0.0
    right_s1: -0.55
    right_w0: 0.0
    right_w1: 1.26
    right_w2: 0.0
- name: untucked
  joints:
    left_e0: -1.19
    left_e1: 1.94
    left_s0: -0.08
    left_s1: -1.0
    left_w0: 0.67
    left_w1: 1.03
    left_w2: -0.5
    right_e0: 1.19
    right_e1: 1.94
    right_s0: 0.08
    right_s1: -1.0
    right_w0: -0.67
    right_w1: 1.03
    right_w2: 0.5
pairs:
- a: head
  b: screen
  reason: adjacent
- a: head
  b: torso
  reason: adjacent
- a: l_gripper_l_finger
  b: l_gripper_l_finger_tip
  reason: adjacent
- a: l_gripper_l_finger
  b: left_gripper_base
  reason: adjacent
- a: l_gripper_r_finger
  b: l_gripper_r_finger_tip
  reason: adjacent
- a: l_gripper_r_finger
  b: left_gripper_base
  reason: adjacent
- a: left_gripper_base
  b: left_hand
  reason: adjacent
- a: left_hand
  b: left_wrist
  reason: adjacent
- a: left_lower_elbow
  b: left_upper_elbow
  reason: adjacent
- a: left_lower_elbow
  b: left_upper_forearm
  reason: adjacent
- a: left_lower_elbow
  b: left_upper_forearm_visual
  reason: adjacent
- a: left_lower_forearm
  b: left_upper_forearm
  reason: adjacent
- a: left_lower_forearm
  b: left_wrist
  reason: adjacent
- a: left_lower_shoulder
  b: left_upper_elbow
  reason: adjacent
- a: left_lower_shoulder
  b: left_upper_elbow_visual
  reason: adjacent
- a: left_lower_shoulder
  b: left_upper_shoulder
  reason: adjacent
- a: left_upper_shoulder
  b: torso
  reason: adjacent
- a: pedestal
  b: torso
  reason: adjacent
- a: r_gripper_l_finger
  b: r_gripper_l_finger_tip
  reason: adjacent
- a: r_gripper_l_finger
  b: right_gripper_base
  reason: adjacent
- a: r_gripper_r_finger
  b: r_gripper_r_finger_tip
  reason: adjacent
- a: r_gripper_r_finger
  b: right_gripper_base
  reason: adjacent
- a: right_gripper_base
  b: right_hand
  reason: adjacent
- a: right_hand
  b: right_wrist
  reason: adjacent
- a: right_lower_elbow
  b: right_upper_elbow
  reason: adjacent
- a: right_lower_elbow
  b: right_upper_forearm
  reason: adjacent
- a: right_lower_elbow
  b: right_upper_forearm_visual
  reason: adjacent
- a: right_lower_forearm
  b: right_upper_forearm
  reason: adjacent
- a: right_lower_forearm
  b: right_wrist
  reason: adjacent
- a: right_lower_shoulder
  b: right_upper_elbow
  reason: adjacent
- a: right_lower_shoulder
  b: right_upper_elbow_visual
  reason: adjacent
- a: right_lower_shoulder
  b: right_upper_shoulder
  reason: adjacent
- a: right_upper_shoulder
  b: torso
  reason: adjacent
- a: sonar_ring
  b: torso
  reason: adjacent
- a: l_gripper_l_finger
  b: l_gripper_r_finger
  reason: default
- a: left_lower_shoulder
  b: torso
  reason: default
- a: left_upper_elbow
  b: left_upper_shoulder
  reason: default
- a: left_upper_forearm_visual
  b: left_wrist
  reason: default
- a: r_gripper_l_finger
  b: r_gripper_r_finger
  reason: default
- a: right_lower_shoulder
  b: torso
  reason: default
- a: right_upper_elbow
  b: right_upper_shoulder
  reason: default
- a: right_upper_forearm_visual
  b: right_wrist
  reason: default
- a: collision_head_link_1
  b: collision_head_link_2
  reason: always
- a: collision_head_link_1
  b: head
  reason: always
- a: collision_head_link_1
  b: screen
  reason: always
- a: collision_head_link_1
  b: sonar_ring
  reason: always
- a: collision_head_link_1
  b: torso
  reason: always
- a: collision_head_link_2
  b: head
  reason: always
- a: collision_head_link_2
  b: screen
  reason: always
- a: collision_head_link_2
  b: sonar_ring
  reason: always
- a: collision_head_link_2
  b: torso
  reason: always
- a: left_lower_elbow
  b: left_upper_elbow_visual
  reason: always
- a: left_lower_forearm
  b: left_upper_forearm_visual
  reason: always
- a: left_upper_forearm
  b: left_upper_forearm_visual
  reason: always
- a: right_lower_elbow
  b: right_upper_elbow_visual
  reason: always
- a: right_lower_forearm
  b: right_upper_forearm_visual
  reason: always
- a: right_upper_forearm
  b: right_upper_forearm_visual
  reason: always
- a: screen
  b: torso
  reason: always
- a: collision_head_link_1
  b: left_lower_shoulder
  reason: never
- a: collision_head_link_1
  b: left_upper_elbow
  reason: never
- a: collision_head_link_1
  b: left_upper_shoulder
  reason: never
- a: collision_head_link_1
  b: pedestal
  reason: never
- a: collision_head_link_1
  b: right_lower_shoulder
  reason: never
- a: collision_head_link_1
  b: right_upper_elbow
  reason: never
- a: collision_head_link_1
  b: right_upper_shoulder
  reason: never
- a: collision_head_link_2
  b: left_lower_shoulder
  reason: never
- a: collision_head_link_2
  b: left_upper_elbow
  reason: never
- a: collision_head_link_2
  b: left_upper_shoulder
  reason: never
- a: collision_head_link_2
  b: pedestal
  reason: never
- a: collision_head_link_2
  b: right_lower_shoulder
  reason: never
- a: collision_head_link_2
  b: right_upper_elbow
  reason: never
- a: collision_head_link_2
  b: right_upper_shoulder
  reason: never
- a: head
  b: left_lower_shoulder
  reason: never
- a: head
  b: left_upper_elbow
  reason: never
- a: head
  b: left_upper_shoulder
  reason: never
- a: head
  b: pedestal
  reason: never
- a: head
  b: right_lower_shoulder
  reason: never
- a: head
  b: right_upper_elbow
  reason: never
- a: head
  b: right_upper_shoulder
  reason: never
- a: head
  b: sonar_ring
  reason: never
- a: l_gripper_l_finger
  b: l_gripper_r_finger_tip
  reason: never
- a: l_gripper_l_finger
  b: left_hand
  reason: never
- a: l_gripper_l_finger
  b: left_lower_elbow
  reason: never
- a: l_gripper_l_finger
  b: left_lower_forearm
  reason: never
- a: l_gripper_l_finger
  b: left_upper_elbow_visual
  reason: never
- a: l_gripper_l_finger
  b: left_upper_forearm
  reason: never
- a: l_gripper_l_finger
  b: left_upper_forearm_visual
  reason: never
- a: l_gripper_l_finger
  b: left_wrist
  reason: never
- a: l_gripper_l_finger_tip
  b: l_gripper_r_finger
  reason: never
- a: l_gripper_l_finger_tip
  b: l_gripper_r_finger_tip
  reason: never
- a: l_gripper_l_finger_tip
  b: left_gripper_base
  reason: never
- a: l_gripper_l_finger_tip
  b: left_hand
  reason: never
- a: l_gripper_l_finger_tip
  b: left_lower_elbow
  reason: never
- a: l_gripper_l_finger_tip
  b: left_lower_forearm
  reason: never
- a: l_gripper_l_finger_tip
  b: left_upper_elbow_visual
  reason: never
- a: l_gripper_l_finger_tip
  b: left_upper_forearm
  reason: never
- a: l_gripper_l_finger_tip
  b: left_upper_forearm_visual
  reason: never
- a: l_gripper_l_finger_tip
  b: left_wrist
  reason: never
- a: l_gripper_r_finger
  b: left_hand
  reason: never
- a: l_gripper_r_finger
  b: left_lower_elbow
  reason: never
- a: l_gripper_r_finger
  b: left_lower_forearm
  reason: never
- a: l_gripper_r_finger
  b: left_upper_elbow_visual
  reason: never
- a: l_gripper_r_finger
  b: left_upper_forearm
  reason: never
- a: l_gripper_r_finger
  b: left_upper_forearm_visual
  reason: never
- a: l_gripper_r_finger
  b: left_wrist
  reason: never
- a: l_gripper_r_finger_tip
  b: left_gripper_base
  reason: never
- a: l_gripper_r_finger_tip
  b: left_hand
  reason: never
- a: l_gripper_r_finger_tip
  b: left_lower_elbow
  reason: never
- a: l_gripper_r_finger_tip
  b: left_lower_forearm
  reason: never
- a: l_gripper_r_finger_tip
  b: left_upper_elbow_visual
  reason: never
- a: l_gripper_r_finger_tip
  b: left_upper_forearm
  reason: never
- a: l_gripper_r_finger_tip
  b: left_upper_forearm_visual
  reason: never
- a: l_gripper_r_finger_tip
  b: left_wrist
  reason: never
- a: left_gripper_base
  b: left_lower_elbow
  reason: never
- a: left_gripper_base
  b: left_lower_forearm
  reason: never
- a: left_gripper_base
  b: left_upper_elbow_visual
  reason: never
- a: left_gripper_base
  b: left_upper_forearm
  reason: never
- a: left_gripper_base
  b: left_upper_forearm_visual
  reason: never
- a: left_gripper_base
  b: left_wrist
  reason: never
- a: left_hand
  b: left_lower_elbow
  reason: never
- a: left_hand
  b: left_lower_forearm
  reason: never
- a: left_hand
  b: left_upper_elbow_visual
  reason: never
- a: left_hand
  b: left_upper_forearm
  reason: never
- a: left_hand
  b: left_upper_forearm_visual
  reason: never
- a: left_lower_elbow
  b: left_lower_forearm
  reason: never
- a: left_lower_elbow
  b: left_lower_shoulder
  reason: never
- a: left_lower_elbow
  b: left_upper_shoulder
  reason: never
- a: left_lower_elbow
  b: left_wrist
  reason: never
- a: left_lower_elbow
  b: pedestal
  reason: never
- a: left_lower_elbow
  b: right_lower_shoulder
  reason: never
- a: left_lower_elbow
  b: right_upper_elbow
  reason: never
- a: left_lower_elbow
  b: right_upper_shoulder
  reason: never
- a: left_lower_elbow
  b: sonar_ring
  reason: never
- a: left_lower_forearm
  b: left_lower_shoulder
  reason: never
- a: left_lower_forearm
  b: left_upper_elbow
  reason: never
- a: left_lower_forearm
  b: left_upper_elbow_visual
  reason: never
- a: left_lower_shoulder
  b: left_upper_forearm
  reason: never
- a: left_lower_shoulder
  b: left_upper_forearm_visual
  reason: never
- a: left_lower_shoulder
  b: pedestal
  reason: never
- a: left_lower_shoulder
  b: right_lower_elbow
  reason: never
- a: left_lower_shoulder
  b: right_lower_shoulder
  reason: never
- a: left_lower_shoulder
  b: right_upper_elbow
  reason: never
- a: left_lower_shoulder
  b: right_upper_elbow_visual
  reason: never
- a: left_lower_shoulder
  b: right_upper_forearm
  reason: never
- a: left_lower_shoulder
  b: right_upper_shoulder
  reason: never
- a: left_lower_shoulder
  b: screen
  reason: never
- a: left_lower_shoulder
  b: sonar_ring
  reason: never
- a: left_upper_elbow
  b: left_upper_elbow_visual
  reason: never
- a: left_upper_elbow
  b: left_upper_forearm
  reason: never
- a: left_upper_elbow
  b: left_upper_forearm_visual
  reason: never
- a: left_upper_elbow
  b: pedestal
  reason: never
- a: left_upper_elbow
  b: right_lower_elbow
  reason: never
- a: left_upper_elbow
  b: right_lower_shoulder
  reason: never
- a: left_upper_elbow
  b: right_upper_elbow
  reason: never
- a: left_upper_elbow
  b: right_upper_elbow_visual
  reason: never
- a: left_upper_elbow
  b: right_upper_shoulder
  reason: never
- a: left_upper_elbow
  b: screen
  reason: never
- a: left_upper_elbow
  b: sonar_ring
  reason: never
- a: left_upper_elbow_visual
  b: left_upper_forearm_visual
  reason: never
- a: left_upper_elbow_visual
  b: left_upper_shoulder
  reason: never
- a: left_upper_elbow_visual
  b: left_wrist
  reason: never
- a: left_upper_elbow_visual
  b: pedestal
  reason: never
- a: left_upper_elbow_visual
  b: right_lower_shoulder
  reason: never
- a: left_upper_elbow_visual
  b: right_upper_elbow
  reason: never
- a: left_upper_elbow_visual
  b: right_upper_shoulder
  reason: never
- a: left_upper_elbow_visual
  b: sonar_ring
  reason: never
- a: left_upper_forearm
  b: left_upper_shoulder
  reason: never
- a: left_upper_forearm
  b: left_wrist
  reason: never
- a: left_upper_forearm
  b: pedestal
  reason: never
- a: left_upper_forearm
  b: right_lower_shoulder
  reason: never
- a: left_upper_forearm
  b: right_upper_shoulder
  reason: never
- a: left_upper_shoulder
  b: pedestal
  reason: never
- a: left_upper_shoulder
  b: right_lower_elbow
  reason: never
- a: left_upper_shoulder
  b: right_lower_shoulder
  reason: never
- a: left_upper_shoulder
  b: right_upper_elbow
  reason: never
- a: left_upper_shoulder
  b: right_upper_elbow_visual
  reason: never
- a: left_upper_shoulder
  b: right_upper_forearm
  reason: never
- a: left_upper_shoulder
  b: right_upper_shoulder
  reason: never
- a: left_upper_shoulder
  b: screen
  reason: never
- a: left_upper_shoulder
  b: sonar_ring
  reason: never
- a: pedestal
  b: right_lower_elbow
  reason: never
- a: pedestal
  b: right_lower_shoulder
  reason: never
- a: pedestal
  b: right_upper_elbow
  reason: never
- a: pedestal
  b: right_upper_elbow_visual
  reason: never
- a: pedestal
  b: right_upper_forearm
  reason: never
- a: pedestal
  b: right_upper_shoulder
  reason: never
- a: pedestal
  b: screen
  reason: never
- a: pedestal
  b: sonar_ring
  reason: never
- a: r_gripper_l_finger
  b: r_gripper_r_finger_tip
  reason: never
- a: r_gripper_l_finger
  b: right_hand
  reason: never
- a: r_gripper_l_finger
  b: right_lower_elbow
  reason: never
- a: r_gripper_l_finger
  b: right_lower_forearm
  reason: never
- a: r_gripper_l_finger
  b: right_upper_elbow_visual
  reason: never
- a: r_gripper_l_finger
  b: right_upper_forearm
  reason: never
- a: r_gripper_l_finger
  b: right_upper_forearm_visual
  reason: never
- a: r_gripper_l_finger
  b: right_wrist
  reason: never
- a: r_gripper_l_finger_tip
  b: r_gripper_r_finger
  reason: never
- a: r_gripper_l_finger_tip
  b: r_gripper_r_finger_tip
  reason: never
- a: r_gripper_l_finger_tip
  b: right_gripper_base
  reason: never
- a: r_gripper_l_finger_tip
  b: right_hand
  reason: never
- a: r_gripper_l_finger_tip
  b: right_lower_elbow
  reason: never
- a: r_gripper_l_finger_tip
  b: right_lower_forearm
  reason: never
- a: r_gripper_l_finger_tip
  b: right_upper_elbow_visual
  reason: never
- a: r_gripper_l_finger_tip
  b: right_upper_forearm
  reason: never
- a: r_gripper_l_finger_tip
  b: right_upper_forearm_visual
  reason: never
- a: r_gripper_l_finger_tip
  b: right_wrist
  reason: never
- a: r_gripper_r_finger
  b: right_hand
  reason: never
- a: r_gripper_r_finger
  b: right_lower_elbow
  reason: never
- a: r_gripper_r_finger
  b: right_lower_forearm
  reason: never
- a: r_gripper_r_finger
  b: right_upper_elbow_visual
  reason: never
- a: r_gripper_r_finger
  b: right_upper_forearm
  reason: never
- a: r_gripper_r_finger
  b: right_upper_forearm_visual
  reason: never
- a: r_gripper_r_finger
  b: right_wrist
  reason: never
- a: r_gripper_r_finger_tip
  b: right_gripper_base
  reason: never
- a: r_gripper_r_finger_tip
  b: right_hand
  reason: never
- a: r_gripper_r_finger_tip
  b: right_lower_elbow
  reason: never
- a: r_gripper_r_finger_tip
  b: right_lower_forearm
  reason: never
- a: r_gripper_r_finger_tip
  b: right_upper_elbow_visual
  reason: never
- a: r_gripper_r_finger_tip
  b: right_upper_forearm
  reason: never
- a: r_gripper_r_finger_tip
  b: right_upper_forearm_visual
  reason: never
- a: r_gripper_r_finger_tip
  b: right_wrist
  reason: never
- a: right_gripper_base
  b: right_lower_elbow
  reason: never
- a: right_gripper_base
  b: right_lower_forearm
  reason: never
- a: right_gripper_base
  b: right_upper_elbow_visual
  reason: never
- a: right_gripper_base
  b: right_upper_forearm
  reason: never
- a: right_gripper_base
  b: right_upper_forearm_visual
  reason: never
- a: right_gripper_base
  b: right_wrist
  reason: never
- a: right_hand
  b: right_lower_elbow
  reason: never
- a: right_hand
  b: right_lower_forearm
  reason: never
- a: right_hand
  b: right_upper_elbow_visual
  reason: never
- a: right_hand
  b: right_upper_forearm
  reason: never
- a: right_hand
  b: right_upper_forearm_visual
  reason: never
- a: right_lower_elbow
  b: right_lower_forearm
  reason: never
- a: right_lower_elbow
  b: right_lower_shoulder
  reason: never
- a: right_lower_elbow
  b: right_upper_shoulder
  reason: never
- a: right_lower_elbow
  b: right_wrist
  reason: never
- a: right_lower_elbow
  b: sonar_ring
  reason: never
- a: right_lower_forearm
  b: right_lower_shoulder
  reason: never
- a: right_lower_forearm
  b: right_upper_elbow
  reason: never
- a: right_lower_forearm
  b: right_upper_elbow_visual
  reason: never
- a: right_lower_shoulder
  b: right_upper_forearm
  reason: never
- a: right_lower_shoulder
  b: right_upper_forearm_visual
  reason: never
- a: right_lower_shoulder
  b: screen
  reason: never
- a: right_lower_shoulder
  b: sonar_ring
  reason: never
- a: right_upper_elbow
  b: right_upper_elbow_visual
  reason: never
- a: right_upper_elbow
  b: right_upper_forearm
  reason: never
- a: right_upper_elbow
  b: right_upper_forearm_visual
  reason: never
- a: right_upper_elbow
  b: screen
  reason: never
- a: right_upper_elbow
  b: sonar_ring
  reason: never
- a: right_upper_elbow_visual
  b: right_upper_forearm_visual
  reason: never
- a: right_upper_elbow_visual
  b: right_upper_shoulder
  reason: never
- a: right_upper_elbow_visual
  b: right_wrist
  reason: never
- a: right_upper_elbow_visual
  b: sonar_ring
  reason: never
- a: right_upper_forearm
  b: right_upper_shoulder
  reason: never
- a: right_upper_forearm
  b: right_wrist
  reason: never
- a: right_upper_shoulder
  b: screen
  reason: never
- a: right_upper_shoulder
  b: sonar_ring
  reason: never
- a: screen
  b: sonar_ring
  reason: never
