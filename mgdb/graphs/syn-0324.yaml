id: syn-0324
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.14393914626983254, volume: 0.07436305732484076,
  height: 0.6647435897435896}
- {id: 1, label: BODY, length: 0.023582007985481653, volume: 0.02914012738853503,
  height: 0.7602564102564102}
- {id: 2, label: LEG_B, length: 0.2430612263127604, volume: 0.23312101910828023, height: 0.24171864171864169}
- {id: 3, label: HEAD, length: 0.07787602648854709, volume: 0.10684713375796177, height: 0.892307692307692}
- {id: 4, label: LOWBODY, length: 0.08174325117068261, volume: 0.2092356687898089,
  height: 0.6153846153846154}
- {id: 5, label: LEG_A, length: 0.24475866516104888, volume: 0.24904458598726112,
  height: 0.2572649572649572}
- {id: 6, label: ARM_A, length: 0.18503967661164697, volume: 0.0982484076433121, height: 0.8374889478337751}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
