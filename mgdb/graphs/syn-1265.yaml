id: syn-1265
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1829740412099483, volume: 0.10619238128370152, height: 0.7298792756539236}
- {id: 1, label: LEG_B, length: 0.2399326845898627, volume: 0.2420420942772656, height: 0.26257545271629773}
- {id: 2, label: BODY, length: 0.07202065694160718, volume: 0.15480953209253784, height: 0.6690140845070424}
- {id: 3, label: HEAD, length: 0.08223029132311174, volume: 0.12741346321099323, height: 0.8934859154929576}
- {id: 4, label: LEG_A, length: 0.232280202970216, volume: 0.2009045051313272, height: 0.275}
- {id: 5, label: ARM_A, length: 0.19056212296525404, volume: 0.16863802400417466,
  height: 0.7266725352112675}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
