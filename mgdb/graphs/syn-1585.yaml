id: syn-1585
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat+knee_raised_r+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
  left_arm_pose: knee_raised_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1855557385631885, volume: 0.09532443983939903, height: 0.7999108734402852}
- {id: 1, label: LEG_B, length: 0.222900854527236, volume: 0.2572205672840306, height: 0.21705426356589144}
- {id: 2, label: LOWBODY, length: 0.0520414507138025, volume: 0.0496049734490351,
  height: 0.48232323232323215}
- {id: 3, label: LOWBODY, length: 0.014205808383952988, volume: 0.012304105685791997,
  height: 0.441077441077441}
- {id: 4, label: BODY, length: 0.061345909572455865, volume: 0.14596554850407978,
  height: 0.5609945609945609}
- {id: 5, label: HEAD, length: 0.08216814357487567, volume: 0.1065924103095454, height: 0.8021390374331552}
- {id: 6, label: LEG_A, length: 0.22605234060795948, volume: 0.2434917756767258, height: 0.21705426356589144}
- {id: 7, label: ARM_A, length: 0.155729754056529, volume: 0.0894961792513923, height: 0.705050505050505}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
