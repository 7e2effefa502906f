id: syn-1514
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.12933818259891494, volume: 0.06604487017897655,
  height: 0.13240857503152587}
- {id: 1, label: ARM_B, length: 0.2020617129438219, volume: 0.10398285858331231, height: 0.560928961748634}
- {id: 2, label: LEG_A, length: 0.10122055426690516, volume: 0.17985883539198386,
  height: 0.38797814207650266}
- {id: 3, label: HEAD, length: 0.08430679264779337, volume: 0.10801613309805898, height: 0.8755122950819674}
- {id: 4, label: BODY, length: 0.08083524786836625, volume: 0.201663725737333, height: 0.5835040983606556}
- {id: 5, label: LEG_A, length: 0.23381849399668853, volume: 0.2412402319132846, height: 0.23522683949675943}
- {id: 6, label: ARM_A, length: 0.16841901567750994, volume: 0.09919334509705066,
  height: 0.6839708561020035}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
