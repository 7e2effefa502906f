id: syn-1131
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1742759079207836, volume: 0.07873945849977808, height: 0.8370786516853931}
- {id: 1, label: BODY, length: 0.020445349702941085, volume: 0.02831779849090102,
  height: 0.6573033707865168}
- {id: 2, label: HEAD, length: 0.08232693127267203, volume: 0.12321349312028405, height: 0.7528089887640449}
- {id: 3, label: LOWBODY, length: 0.07161708900972576, volume: 0.16262760763426543,
  height: 0.5617977528089888}
- {id: 4, label: LEG_B, length: 0.2533394485309353, volume: 0.275277407900577, height: 0.23667224480038243}
- {id: 5, label: ARM_A, length: 0.152197228869428, volume: 0.1087438970261873, height: 0.5877268798617112}
- {id: 6, label: LEG_A, length: 0.20556307177878647, volume: 0.2197958277851753, height: 0.37522176227084575}
- {id: 7, label: UNLABELED, length: 0.02044534970294108, volume: 0.0006213936972924988,
  height: 0.44382022471910115}
- {id: 8, label: UNLABELED, length: 0.01978962321178668, volume: 0.0026631158455392807,
  height: 0.43820224719101125}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
