id: syn-2319
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1924326881316378, volume: 0.10661543098251959, height: 0.8008040935672512}
- {id: 1, label: LEG_B, length: 0.24120117770057334, volume: 0.23764315852923448,
  height: 0.28289473684210525}
- {id: 2, label: BODY, length: 0.07310814928394319, volume: 0.18248945147679327, height: 0.665296052631579}
- {id: 3, label: HEAD, length: 0.08476248216057976, volume: 0.12590415913200723, height: 0.8939628482972135}
- {id: 4, label: LEG_A, length: 0.2429418403829379, volume: 0.2383212778782399, height: 0.2673572228443448}
- {id: 5, label: ARM_A, length: 0.1655536623403279, volume: 0.10902652200120554, height: 0.8452012383900929}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
