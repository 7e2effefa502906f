id: syn-3620
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.024660801779666335, volume: 0.0022060175255836753,
  height: 0.577922077922078}
- {id: 1, label: UNLABELED, length: 0.015585785793071058, volume: 0.0006740609105950119,
  height: 0.5909090909090908}
- {id: 2, label: ARM_B, length: 0.13843238208854705, volume: 0.08290949200318647,
  height: 0.7532467532467533}
- {id: 3, label: BODY, length: 0.02303609224017786, volume: 0.028739506097187326,
  height: 0.7783549783549782}
- {id: 4, label: HEAD, length: 0.07470696147002638, volume: 0.12807157301305225, height: 0.9025974025974025}
- {id: 5, label: LOWBODY, length: 0.06808912547768677, volume: 0.16967951467614437,
  height: 0.6564625850340136}
- {id: 6, label: LEG_B, length: 0.20826795508883666, volume: 0.22752619645811628,
  height: 0.28658008658008655}
- {id: 7, label: LEG_A, length: 0.23229933527481805, volume: 0.24603223236717933,
  height: 0.2687312687312686}
- {id: 8, label: ARM_A, length: 0.16303571104771747, volume: 0.11140388504197561,
  height: 0.8497580850522025}
- {id: 9, label: UNLABELED, length: 0.023466053259385524, volume: 0.000919173968993198,
  height: 0.854978354978355}
- {id: 10, label: UNLABELED, length: 0.028419796480066768, volume: 0.001838347937986396,
  height: 0.8385899814471243}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [8, 9]
- [8, 10]
- [9, 10]
