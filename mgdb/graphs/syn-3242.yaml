id: syn-3242
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.18363872926551597, volume: 0.1511531190926276, height: 0.5631089217296114}
- {id: 1, label: BODY, length: 0.07607761752845268, volume: 0.1698298676748582, height: 0.5517241379310345}
- {id: 2, label: UNLABELED, length: 0.015155985845304823, volume: 0.0077882797731569,
  height: 0.6551724137931034}
- {id: 3, label: HEAD, length: 0.07829643881771414, volume: 0.11780718336483932, height: 0.7528735632183908}
- {id: 4, label: LEG_B, length: 0.24077208032327993, volume: 0.19924385633270322,
  height: 0.21054976387775104}
- {id: 5, label: ARM_A, length: 0.16189378114030742, volume: 0.09739130434782609,
  height: 0.8279569892473119}
- {id: 6, label: UNLABELED, length: 0.013516196270186263, volume: 0.009376181474480152,
  height: 0.4469987228607918}
- {id: 7, label: LEG_A, length: 0.23064917080923883, volume: 0.24741020793950852,
  height: 0.23477622890682326}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
- [6, 7]
