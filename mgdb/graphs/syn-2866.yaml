id: syn-2866
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1718684152454061, volume: 0.08640628409338863, height: 0.7253869969040249}
- {id: 1, label: LOWBODY, length: 0.07872073354812217, volume: 0.18044948723543533,
  height: 0.5842105263157894}
- {id: 2, label: BODY, length: 0.018240752775724487, volume: 0.019092297621645212,
  height: 0.6789473684210526}
- {id: 3, label: HEAD, length: 0.07179297048364455, volume: 0.1121536111717216, height: 0.7684210526315791}
- {id: 4, label: LEG_B, length: 0.24881757392904177, volume: 0.25583678813004584,
  height: 0.25263157894736843}
- {id: 5, label: ARM_A, length: 0.15625491254138457, volume: 0.08913375518219507,
  height: 0.8473684210526317}
- {id: 6, label: LEG_A, length: 0.2543046414766764, volume: 0.2569277765655684, height: 0.240080971659919}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
