id: syn-1160
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+knee_raised_l+knee_raised_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17953941399454848, volume: 0.08101356174161314,
  height: 0.8370786516853931}
- {id: 1, label: BODY, length: 0.021062843099622128, volume: 0.027569593147751606,
  height: 0.6573033707865168}
- {id: 2, label: HEAD, length: 0.08481338110935915, volume: 0.118576017130621, height: 0.7528089887640449}
- {id: 3, label: LOWBODY, length: 0.07378007864773924, volume: 0.15988579586009993,
  height: 0.5617977528089888}
- {id: 4, label: LEG_B, length: 0.258285352962222, volume: 0.2774803711634547, height: 0.2415730337078651}
- {id: 5, label: ARM_A, length: 0.1707474129045081, volume: 0.11465024982155603, height: 0.6348314606741572}
- {id: 6, label: LEG_A, length: 0.21177151728200092, volume: 0.22082441113490364,
  height: 0.37522176227084575}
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
