id: syn-2840
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1696300349271093, volume: 0.09715977629126, height: 0.8136427566807315}
- {id: 1, label: LEG_B, length: 0.22699634423226425, volume: 0.2290821361991446, height: 0.29122901517191846}
- {id: 2, label: HEAD, length: 0.06965040706178902, volume: 0.11382827064371091, height: 0.9105485232067511}
- {id: 3, label: BODY, length: 0.08584429936295862, volume: 0.20824651825858098, height: 0.6964507321916108}
- {id: 4, label: LEG_A, length: 0.24224222760569122, volume: 0.25912929049237854,
  height: 0.28756897111327484}
- {id: 5, label: ARM_A, length: 0.18170504084098296, volume: 0.0910187520561465, height: 0.8557628247834774}
- {id: 6, label: UNLABELED, length: 0.023931645969204895, volume: 0.0015352560587783746,
  height: 0.8556962025316455}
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
- [5, 6]
