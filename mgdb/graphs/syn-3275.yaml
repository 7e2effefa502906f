id: syn-3275
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.1688686004419429, volume: 0.1056470411309121, height: 0.7812925170068026}
- {id: 1, label: LEG_B, length: 0.24291319316646062, volume: 0.24392811489585683,
  height: 0.25746031746031744}
- {id: 2, label: BODY, length: 0.07932432027791471, volume: 0.1991127152417475, height: 0.6490299823633158}
- {id: 3, label: HEAD_UPARM, length: 0.2699300024157671, volume: 0.22174599593954436,
  height: 0.8897124887690926}
- {id: 4, label: LEG_A, length: 0.23896388369791466, volume: 0.22956613279193927,
  height: 0.26224248564674096}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
