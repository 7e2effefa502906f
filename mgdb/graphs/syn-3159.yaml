id: syn-3159
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together+arm_raised_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
  left_arm_pose: arm_raised_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23395429704446305, volume: 0.10041935000748839,
  height: 0.6950171821305843}
- {id: 1, label: BODY_LEGS, length: 0.38637365788801786, volume: 0.6714093155608806,
  height: 0.3149015932521087}
- {id: 2, label: BODY, length: 0.024633341325052325, volume: 0.012505616294743147,
  height: 0.6649484536082475}
- {id: 3, label: HEAD, length: 0.10551887400402657, volume: 0.11973940392391791, height: 0.7628865979381444}
- {id: 4, label: ARM_A, length: 0.24951982973844022, volume: 0.09592631421296989,
  height: 0.8444771723122237}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
