id: syn-0275
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17559716822852484, volume: 0.09586090167718112,
  height: 0.6787450287229342}
- {id: 1, label: LEG_B, length: 0.23772552605454617, volume: 0.24311432528081245,
  height: 0.4029973071068963}
- {id: 2, label: BODY, length: 0.0909728687150033, volume: 0.2368056624096015, height: 0.6920345002536783}
- {id: 3, label: HEAD, length: 0.06637225562884738, volume: 0.09632251115556241, height: 0.9167544783983141}
- {id: 4, label: ARM_A, length: 0.18067025738051753, volume: 0.09247576550238498,
  height: 0.682791095890411}
- {id: 5, label: LEG_A, length: 0.24866192399256087, volume: 0.23542083397445765,
  height: 0.2622019279553525}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
