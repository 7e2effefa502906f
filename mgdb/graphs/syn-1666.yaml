id: syn-1666
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15948817016092529, volume: 0.09830287206266318,
  height: 0.6980056980056981}
- {id: 1, label: LEG_B, length: 0.23169554268389514, volume: 0.2506527415143603, height: 0.39853033145716066}
- {id: 2, label: BODY, length: 0.09636888910959013, volume: 0.20026109660574412, height: 0.6791101055806938}
- {id: 3, label: HEAD, length: 0.07895194523088021, volume: 0.10757180156657964, height: 0.9030448717948717}
- {id: 4, label: ARM_A, length: 0.19506483641087774, volume: 0.14503916449086163,
  height: 0.7200854700854701}
- {id: 5, label: LEG_A, length: 0.23843061640383145, volume: 0.19817232375979113,
  height: 0.24158653846153844}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
