id: syn-1166
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_r+knee_raised_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_r
  left_arm_pose: knee_raised_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17032285023576876, volume: 0.10349379565255655,
  height: 0.8691112190383683}
- {id: 1, label: LEG_B, length: 0.2272300146756083, volume: 0.23875737041274314, height: 0.2622401073105297}
- {id: 2, label: LOWBODY, length: 0.07428513712525653, volume: 0.18041010296576607,
  height: 0.6492957746478873}
- {id: 3, label: BODY, length: 0.053261243035148724, volume: 0.0330018481034938, height: 0.7522407170294493}
- {id: 4, label: HEAD, length: 0.08564136747412672, volume: 0.1405438704567456, height: 0.8930457746478874}
- {id: 5, label: LEG_A, length: 0.22298034500095132, volume: 0.21825222212443898,
  height: 0.2746478873239437}
- {id: 6, label: ARM_A, length: 0.16627904245313965, volume: 0.08554079028425593,
  height: 0.8229723166585723}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
