id: syn-1151
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18578273265622067, volume: 0.10015676711374326,
  height: 0.7340796019900497}
- {id: 1, label: BODY, length: 0.08185330277032903, volume: 0.1704406897753005, height: 0.6565505804311774}
- {id: 2, label: HEAD, length: 0.08453450865243108, volume: 0.14283225918829473, height: 0.8875932835820896}
- {id: 3, label: LEG_B, length: 0.26023983344614615, volume: 0.26545897927190387,
  height: 0.26732192695061274}
- {id: 4, label: ARM_A, length: 0.15576338455453229, volume: 0.11078209371189689,
  height: 0.6535591274397244}
- {id: 5, label: LEG_A, length: 0.23182623792034068, volume: 0.21032921093886084,
  height: 0.2695496874601352}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
