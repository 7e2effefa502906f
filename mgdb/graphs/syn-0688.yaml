id: syn-0688
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17928211029649224, volume: 0.10731381498385839,
  height: 0.7376543209876544}
- {id: 1, label: BODY, length: 0.08096267624783432, volume: 0.1995992430145831, height: 0.6256944444444443}
- {id: 2, label: LEG_B, length: 0.24339999052152184, volume: 0.24512968941333632,
  height: 0.2574013157894736}
- {id: 3, label: UNLABELED, length: 0.017185620650272144, volume: 0.009462317711232328,
  height: 0.7638888888888887}
- {id: 4, label: HEAD, length: 0.0842159281753272, volume: 0.11766670377379496, height: 0.8906249999999999}
- {id: 5, label: LEG_A, length: 0.24538731231199917, volume: 0.2285428030724702, height: 0.2572408536585365}
- {id: 6, label: ARM_A, length: 0.14956636179655314, volume: 0.0922854280307247, height: 0.6781249999999999}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
