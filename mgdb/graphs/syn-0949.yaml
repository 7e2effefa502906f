id: syn-0949
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19400525038325567, volume: 0.11335417597141581,
  height: 0.8205652025876744}
- {id: 1, label: BODY, length: 0.07538261975133488, volume: 0.15712371594461813, height: 0.5625468164794006}
- {id: 2, label: LEG_B, length: 0.2508030627203662, volume: 0.27619472979008486, height: 0.23667224480038243}
- {id: 3, label: HEAD, length: 0.07904976016887705, volume: 0.12067887449754354, height: 0.7464887640449437}
- {id: 4, label: LEG_A, length: 0.20350501385902645, volume: 0.22072353729343458,
  height: 0.37522176227084575}
- {id: 5, label: ARM_A, length: 0.19725429311713988, volume: 0.11192496650290308,
  height: 0.8205652025876744}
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
