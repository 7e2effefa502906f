id: syn-2749
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.20110159733753197, volume: 0.10348912341158735,
  height: 0.8907738095238097}
- {id: 1, label: LEG_B, length: 0.2343411060002524, volume: 0.2622227008399742, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07052483046777909, volume: 0.17725608442817145, height: 0.6792717086834735}
- {id: 3, label: LEG_A, length: 0.23434110600025237, volume: 0.25123842343312514,
  height: 0.27050264550264547}
- {id: 4, label: HEAD, length: 0.07788559497261337, volume: 0.11339651087658842, height: 0.8981481481481483}
- {id: 5, label: ARM_A, length: 0.18180576522157088, volume: 0.09239715701055352,
  height: 0.8405388471177945}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
