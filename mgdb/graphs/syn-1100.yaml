id: syn-1100
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18112122923755655, volume: 0.11187684596795848,
  height: 0.6469735411380935}
- {id: 1, label: BODY, length: 0.07601539563994966, volume: 0.15725409469256243, height: 0.5625468164794006}
- {id: 2, label: LEG_B, length: 0.252908350801408, volume: 0.2772755750469883, height: 0.23667224480038243}
- {id: 3, label: HEAD, length: 0.08583166834491107, volume: 0.12458605566991857, height: 0.7464887640449437}
- {id: 4, label: LEG_A, length: 0.20521327322182115, volume: 0.22115814910946033,
  height: 0.37522176227084575}
- {id: 5, label: ARM_A, length: 0.19891008275435354, volume: 0.10784927951311198,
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
