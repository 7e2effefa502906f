id: syn-3284
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.16838924810428532, volume: 0.09579351343216194,
  height: 0.8240609496810772}
- {id: 1, label: BODY, length: 0.07965436247891869, volume: 0.17804198961547144, height: 0.6696787148594378}
- {id: 2, label: LEG_B, length: 0.24006469346301249, volume: 0.24779893144706147,
  height: 0.2673334848829279}
- {id: 3, label: HEAD, length: 0.08272068535593587, volume: 0.11746557303032584, height: 0.9079651941097725}
- {id: 4, label: UNLABELED, length: 0.013410851081344677, volume: 0.007750771314621116,
  height: 0.5568942436412315}
- {id: 5, label: ARM_A, length: 0.18908435161299955, volume: 0.1535104221536609, height: 0.7281124497991968}
- {id: 6, label: LEG_A, length: 0.22667580790350345, volume: 0.19963879900669726,
  height: 0.24979919678714863}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
