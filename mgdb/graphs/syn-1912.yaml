id: syn-1912
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_r+rest+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_r
  left_arm_pose: rest
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19125609847765818, volume: 0.10148823811809889,
  height: 0.8727619047619046}
- {id: 1, label: LEG_B, length: 0.25733679794201214, volume: 0.24445511281805088,
  height: 0.25711583924349873}
- {id: 2, label: BODY, length: 0.0796165256260969, volume: 0.2028804608737398, height: 0.6669281045751635}
- {id: 3, label: HEAD, length: 0.07697997983891584, volume: 0.11752280364858377, height: 0.8991666666666666}
- {id: 4, label: LEG_A, length: 0.20927997471108964, volume: 0.23581373019683147,
  height: 0.2934472934472933}
- {id: 5, label: ARM_A, length: 0.16263334691526674, volume: 0.09716754680748918,
  height: 0.7415637860082304}
- {id: 6, label: UNLABELED, length: 0.022897276488960543, volume: 0.0006721075372059529,
  height: 0.6144444444444443}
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
- [5, 6]
