id: syn-0644
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18684128197268496, volume: 0.12052615478739676,
  height: 0.5867446393762182}
- {id: 1, label: LEG_B, length: 0.13585600232638662, volume: 0.07820944223513816,
  height: 0.17032163742690062}
- {id: 2, label: LEG_A, length: 0.08682595161462449, volume: 0.17681248088100338,
  height: 0.41729323308270677}
- {id: 3, label: BODY, length: 0.07414923320667215, volume: 0.16263893137554808, height: 0.5889724310776943}
- {id: 4, label: HEAD, length: 0.09006041225975644, volume: 0.12001631487712858, height: 0.8673245614035089}
- {id: 5, label: LEG_A, length: 0.22314120911614552, volume: 0.2499235240134598, height: 0.2588904694167853}
- {id: 6, label: ARM_A, length: 0.2031259095037298, volume: 0.09187315183032528, height: 0.653084323712507}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
