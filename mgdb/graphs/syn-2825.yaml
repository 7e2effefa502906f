id: syn-2825
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1799943668309107, volume: 0.08161953727506426, height: 0.6544401544401545}
- {id: 1, label: HEAD, length: 0.06943918329805944, volume: 0.10604113110539845, height: 0.9054054054054054}
- {id: 2, label: LOWBODY, length: 0.08378482354975193, volume: 0.21326049700085686,
  height: 0.6421421421421419}
- {id: 3, label: BODY, length: 0.019717217393728708, volume: 0.012210796915167094,
  height: 0.7882882882882882}
- {id: 4, label: LEG_B, length: 0.25264786410894574, volume: 0.23971722365038559,
  height: 0.2591591591591591}
- {id: 5, label: LEG_A, length: 0.23471981243716034, volume: 0.2467866323907455, height: 0.282921219091432}
- {id: 6, label: ARM_A, length: 0.15969673238144322, volume: 0.10036418166238216,
  height: 0.8109515765765766}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 6]
- [4, 5]
