id: syn-0741
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat+kick_r+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
  left_arm_pose: kick_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19857013158929276, volume: 0.10011616855000528,
  height: 0.7922794117647057}
- {id: 1, label: LEG_B, length: 0.22583491480875287, volume: 0.2550427711479565, height: 0.22497106481481483}
- {id: 2, label: BODY, length: 0.06899723602493586, volume: 0.1623191466891963, height: 0.5316506410256409}
- {id: 3, label: HEAD, length: 0.0906430657827281, volume: 0.118491921005386, height: 0.7724609375}
- {id: 4, label: LEG_A, length: 0.22254122479789631, volume: 0.26465307846657515,
  height: 0.23029279279279283}
- {id: 5, label: ARM_A, length: 0.19341342699639405, volume: 0.09937691414088076,
  height: 0.6723632812499999}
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
