id: syn-0661
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16282104685732965, volume: 0.11011937967198485,
  height: 0.7263808139534884}
- {id: 1, label: LEG_B, length: 0.24931273346856223, volume: 0.24511882182305034,
  height: 0.23428995546759018}
- {id: 2, label: BODY, length: 0.07326372480907765, volume: 0.18632154412585075, height: 0.5763081395348837}
- {id: 3, label: HEAD, length: 0.07859880708324868, volume: 0.11937967198482652, height: 0.7725290697674418}
- {id: 4, label: LEG_A, length: 0.2528694549846762, volume: 0.23451969206738815, height: 0.23404255319148926}
- {id: 5, label: ARM_A, length: 0.18313423279710567, volume: 0.10454089032689948,
  height: 0.8372093023255813}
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
