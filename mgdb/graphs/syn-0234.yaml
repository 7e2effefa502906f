id: syn-0234
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l+t_pose+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
  left_arm_pose: t_pose
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1895846374108036, volume: 0.10226914591868894, height: 0.771404109589041}
- {id: 1, label: LEG_B, length: 0.2587008250311344, volume: 0.26284273558146865, height: 0.26900933095096274}
- {id: 2, label: BODY, length: 0.0743721241328327, volume: 0.1846832650488497, height: 0.6852359208523591}
- {id: 3, label: HEAD, length: 0.07808932521446824, volume: 0.1090450677592184, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.23441725339984087, volume: 0.23731484399621808,
  height: 0.44661883018047405}
- {id: 5, label: ARM_A, length: 0.16483583481092018, volume: 0.10384494169555625,
  height: 0.8390410958904111}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
