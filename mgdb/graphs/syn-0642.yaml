id: syn-0642
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1543798149683323, volume: 0.10376091336467427, height: 0.7644927536231884}
- {id: 1, label: LEG_B, length: 0.24049393726154386, volume: 0.22274457130064917,
  height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.08200130765677896, volume: 0.20875307812849786, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.08466864422507774, volume: 0.12245354824266844, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.24774854365409799, volume: 0.23819117976270426,
  height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.19070775223416905, volume: 0.1040967092008059, height: 0.7226702508960573}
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
