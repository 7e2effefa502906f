id: syn-2814
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1756159168706632, volume: 0.10477707006369429, height: 0.7479729729729729}
- {id: 1, label: BODY, length: 0.07962215306474994, volume: 0.18418259023354563, height: 0.6431587837837837}
- {id: 2, label: LEG_B, length: 0.26164859670545215, volume: 0.24946921443736733,
  height: 0.2652761457109283}
- {id: 3, label: HEAD, length: 0.08459614741387259, volume: 0.11740976645435244, height: 0.8906995230524641}
- {id: 4, label: LEG_A, length: 0.23718285656287919, volume: 0.24416135881104034,
  height: 0.282921219091432}
- {id: 5, label: ARM_A, length: 0.16133432938238298, volume: 0.1, height: 0.6794294294294294}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
