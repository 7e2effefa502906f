id: syn-0636
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1532427723169829, volume: 0.09423331860362351, height: 0.7114726027397261}
- {id: 1, label: LEG_B, length: 0.23429126950202, volume: 0.23475475033141846, height: 0.40330741700604716}
- {id: 2, label: HEAD, length: 0.08366654059834223, volume: 0.11886875828546178, height: 0.9027397260273973}
- {id: 3, label: BODY, length: 0.07629910219299506, volume: 0.18758285461776403, height: 0.6788975864318331}
- {id: 4, label: LEG_A, length: 0.2644943260830926, volume: 0.25530269553689794, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.18800598930656726, volume: 0.1092576226248343, height: 0.8482772934827728}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
