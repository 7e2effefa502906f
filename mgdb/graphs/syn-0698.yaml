id: syn-0698
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15992727875253812, volume: 0.10561128872230185,
  height: 0.7644927536231884}
- {id: 1, label: LEG_B, length: 0.2581337258686377, volume: 0.24694080035277258, height: 0.2669753086419752}
- {id: 2, label: BODY, length: 0.0830157451639556, volume: 0.1917098445595855, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.08816068372683147, volume: 0.12887223018410318, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.2510680010887545, volume: 0.22588468746554957, height: 0.2777777777777778}
- {id: 5, label: ARM_A, length: 0.15969456539928267, volume: 0.10098114871568736,
  height: 0.6967592592592593}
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
