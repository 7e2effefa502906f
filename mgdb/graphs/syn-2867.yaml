id: syn-2867
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17480364831689293, volume: 0.10031621415330934,
  height: 0.7152777777777777}
- {id: 1, label: HEAD, length: 0.08006567509649352, volume: 0.1100207174790099, height: 0.7784210526315791}
- {id: 2, label: BODY, length: 0.09036362430995831, volume: 0.20030531021698833, height: 0.5950779727095518}
- {id: 3, label: LEG_B, length: 0.2557529795393834, volume: 0.24501144913313705, height: 0.22840755735492577}
- {id: 4, label: ARM_A, length: 0.167225215473302, volume: 0.08766764802093556, height: 0.8523593466424683}
- {id: 5, label: LEG_A, length: 0.23178885726396994, volume: 0.25667866099661973,
  height: 0.39722222222222214}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
