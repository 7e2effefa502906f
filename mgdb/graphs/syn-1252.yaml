id: syn-1252
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1619011402102389, volume: 0.08076410484229231, height: 0.8370786516853931}
- {id: 1, label: BODY, length: 0.018993591646688394, volume: 0.02745446468236339,
  height: 0.6573033707865168}
- {id: 2, label: HEAD, length: 0.07364007418771798, volume: 0.08138605064415814, height: 0.747191011235955}
- {id: 3, label: LOWBODY, length: 0.066531791499736, volume: 0.15912927587738782,
  height: 0.5617977528089888}
- {id: 4, label: LEG_B, length: 0.23535063490264638, volume: 0.27472234562416703,
  height: 0.23667224480038243}
- {id: 5, label: ARM_A, length: 0.08887023149955406, volume: 0.09275877387827632,
  height: 0.7043539325842697}
- {id: 6, label: HEAD, length: 0.0817761083344558, volume: 0.02025766326077299, height: 0.7902621722846442}
- {id: 7, label: LEG_A, length: 0.1909667039074179, volume: 0.2195468680586406, height: 0.37522176227084575}
- {id: 8, label: LOWARM_A, length: 0.08196972381154441, volume: 0.043980453131941356,
  height: 0.8230337078651685}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
