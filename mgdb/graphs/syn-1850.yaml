id: syn-1850
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.22649584669623044, volume: 0.09119095385737735,
  height: 0.6559198542805099}
- {id: 1, label: LEG_B, length: 0.2923684045029701, volume: 0.2737552434798468, height: 0.25243236038917766}
- {id: 2, label: HEAD_UPARM, length: 0.10045948979220341, volume: 0.14399051614079883,
  height: 0.8763661202185794}
- {id: 3, label: BODY_ARM, length: 0.09719552982922686, volume: 0.23536385190589093,
  height: 0.6144125683060109}
- {id: 4, label: LEG_A, length: 0.2834807291793693, volume: 0.2556994346160861, height: 0.24163667866186864}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
