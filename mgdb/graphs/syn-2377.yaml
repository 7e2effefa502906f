id: syn-2377
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18419907334355298, volume: 0.11244467781861826,
  height: 0.7177419354838709}
- {id: 1, label: LEG_B, length: 0.21762005777319907, volume: 0.23321581276723427,
  height: 0.27246732026143794}
- {id: 2, label: BODY, length: 0.08548666064656761, volume: 0.1919585927537319, height: 0.6185121107266436}
- {id: 3, label: HEAD, length: 0.08513367676694847, volume: 0.12474683069537168, height: 0.8814878892733565}
- {id: 4, label: LEG_A, length: 0.22772033909301495, volume: 0.22939014327507312,
  height: 0.2657563025210084}
- {id: 5, label: ARM_A, length: 0.152378029181333, volume: 0.10441827319780961, height: 0.6766666666666666}
- {id: 6, label: UNLABELED, length: 0.022795611780174023, volume: 0.0015752756732428173,
  height: 0.4791666666666667}
- {id: 7, label: UNLABELED, length: 0.02466655141520977, volume: 0.0022503938189183106,
  height: 0.4803921568627451}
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
- [5, 7]
- [6, 7]
