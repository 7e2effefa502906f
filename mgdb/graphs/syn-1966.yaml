id: syn-1966
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2379896965812818, volume: 0.23087792012057268, height: 0.3994298384542287}
- {id: 1, label: ARM_B, length: 0.16930054070431402, volume: 0.10418236623963827,
  height: 0.6859925788497215}
- {id: 2, label: BODY, length: 0.08181407690884233, volume: 0.17275810097965333, height: 0.6826298701298701}
- {id: 3, label: LEG_A, length: 0.2666628919179743, volume: 0.26488319517709114, height: 0.2638146167557932}
- {id: 4, label: HEAD, length: 0.07783567898045202, volume: 0.12330444611906555, height: 0.9017857142857142}
- {id: 5, label: ARM_A, length: 0.16639711490713557, volume: 0.10399397136397888,
  height: 0.7699443413729128}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
