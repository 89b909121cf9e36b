# Configuration- and direction-dependent joint torque limits of the human arm, Pi(q, qdot) of thesis
# Eq. 7.8-7.10, for fhrc_core::comfort::HumanStrength. Replace this file with your own data (same
# keys) to model a particular operator; unknown keys are errors.
#
# Source of the curves: the RBDL muscle addon's "Gymnast" whole-body set (Millard et al., J. Biomech.
# 2019; RBDL addons/muscle/Millard2016TorqueMuscle.cc, table GymnastWholeBody, zlib licence), itself
# from Jackson (2010) and Kentel et al. (2011). The thesis used the data of Tanaka et al. (2014),
# which is not public. One subject: an elite male gymnast, 21 years, 69.6 kg, 1.732 m.
#
# Model of one direction of one joint (angles rad, speeds rad/s, torques N m):
#   tau_max(theta, omega) = scale * tau_iso * tA(theta) * tV(omega / omega_max)
#   tA(theta) = exp(-(theta - theta_0)^2 / (2 sigma^2))    (RBDL's active torque-angle curve is a
#                                                          C2 Bezier fit of this Gaussian)
#   tV: Hill hyperbola through tV(0) = 1, tV(0.5) = tv_half, tV(1) = 0 when the joint turns in the
#       direction of the torque (concentric), rising smoothly to tv_ecc when it turns against it
#   passive(theta) = scale * tau_iso * x^2, x = (theta - theta_p0) / (theta_p1 - theta_p0) where
#       x > 0, else 0: the stretched group's elastic torque, acting in the group's direction (RBDL:
#       0 at theta_p0, tau_iso at theta_p1; its Bezier shape is approximated by the parabola)
#
# Angles follow the anatomical conventions of the RBDL figures, which are the joint angles of the
# arm in urdf/human_arm.urdf (fhrc_core::comfort::HumanArm): positive = shoulder horizontal
# abduction, shoulder flexion (elevation), shoulder external rotation, elbow flexion, forearm
# supination, wrist flexion, wrist ulnar deviation. Each joint has a `positive` group (producing
# positive torque) and a `negative` group. RBDL's curves have no coupling between joints, so they
# hold near the measured postures; the arm model's plane-of-elevation shoulder is mapped onto them
# one to one (an approximation).
#
# Scaling to an operator: tau_iso is multiplied by
#   scale = population_factor * (mass * height) / (reference_mass * reference_height)
# The (mass x height) normalisation of joint strength is that of Anderson, Madigan & Nussbaum
# (J. Biomech. 2007). population_factor turns the elite gymnast into an average operator: no
# published value was found; 0.7 is the middle of the 0.6-0.8 commonly assumed for untrained
# adults. It multiplies every limit, and so every muscular comfort value, by the same factor: it
# changes no comfort ranking and no planner's choice.
reference_mass: 69.6
reference_height: 1.732
population_factor: 0.7
joints:
  - name: shoulder_plane
    positive: {name: horizontal_abduction, tau_iso: 94.6839, omega_max: 18.0, theta_0: -0.277611, sigma: 2.37086, tv_ecc: 1.23042, tv_half: 0.224227, theta_p0: -0.523599, theta_p1: -1.0472}
    negative: {name: horizontal_adduction, tau_iso: 128.496, omega_max: 18.05, theta_0: 0.839204, sigma: 1.28041, tv_ecc: 1.25856, tv_half: 0.214179, theta_p0: 1.5708, theta_p1: 2.26893}
  - name: shoulder_elevation
    positive: {name: flexion, tau_iso: 91.1388, omega_max: 19.0764, theta_0: 0.890118, sigma: 1.2898, tv_ecc: 1.23011, tv_half: 0.249656, theta_p0: -0.523599, theta_p1: -1.0472}
    negative: {name: extension, tau_iso: 127.401, omega_max: 16.249, theta_0: 2.14675, sigma: 1.83085, tv_ecc: 1.1, tv_half: 0.250134, theta_p0: 2.8291, theta_p1: 3.55835}
  - name: shoulder_rotation
    positive: {name: external_rotation, tau_iso: 43.5837, omega_max: 18.0, theta_0: -0.670796, sigma: 1.98361, tv_ecc: 1.35664, tv_half: 0.229104, theta_p0: -1.0472, theta_p1: -1.5708}
    negative: {name: internal_rotation, tau_iso: 50.522, omega_max: 19.47, theta_0: -1.18761, sigma: 2.80524, tv_ecc: 1.27634, tv_half: 0.285399, theta_p0: 1.39626, theta_p1: 1.91986}
  - name: elbow
    positive: {name: flexion, tau_iso: 101.384, omega_max: 18.1, theta_0: 0.33, sigma: 3.62155, tv_ecc: 1.37223, tv_half: 0.189909, theta_p0: 0.0, theta_p1: -0.174533}
    negative: {name: extension, tau_iso: 69.8728, omega_max: 18.45, theta_0: 1.64319, sigma: 1.30795, tv_ecc: 1.31709, tv_half: 0.189676, theta_p0: 2.0944, theta_p1: 2.61799}
  - name: forearm_rotation
    positive: {name: supination, tau_iso: 13.5361, omega_max: 35.45, theta_0: -0.209204, sigma: 1.33735, tv_ecc: 1.23945, tv_half: 0.250544, theta_p0: -0.785398, theta_p1: -1.5708}
    negative: {name: pronation, tau_iso: 12.976, omega_max: 27.88, theta_0: -0.212389, sigma: 0.991803, tv_ecc: 1.3877, tv_half: 0.207506, theta_p0: 0.785398, theta_p1: 1.5708}
  - name: wrist_flexion
    positive: {name: flexion, tau_iso: 39.2252, omega_max: 36.3901, theta_0: 0.663225, sigma: 1.71042, tv_ecc: 1.14, tv_half: 0.115456, theta_p0: -0.793739, theta_p1: -1.49714}
    negative: {name: extension, tau_iso: 15.5653, omega_max: 36.5472, theta_0: 1.55334, sigma: 1.38928, tv_ecc: 1.16875, tv_half: 0.115356, theta_p0: 1.0472, theta_p1: 1.5708}
  - name: wrist_deviation
    positive: {name: ulnar_deviation, tau_iso: 31.4217, omega_max: 18.02, theta_0: 0.43, sigma: 1.47849, tv_ecc: 1.34817, tv_half: 0.196913, theta_p0: 0.0, theta_p1: -0.523599}
    negative: {name: radial_deviation, tau_iso: 23.8345, omega_max: 21.77, theta_0: -1.14319, sigma: 2.56082, tv_ecc: 1.31466, tv_half: 0.2092, theta_p0: 0.349066, theta_p1: 0.872665}
