id: syn-0297
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+lunge_l+knee_raised_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: lunge_l
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.161513363888045, volume: 0.09822131276562253, height: 0.6721893491124258}
- {id: 1, label: LEG_B, length: 0.24334231324279665, volume: 0.23028490476940028,
  height: 0.24171864171864169}
- {id: 2, label: BODY, length: 0.08471818991372147, volume: 0.2169053990240831, height: 0.6233974358974358}
- {id: 3, label: HEAD, length: 0.08555751932758193, volume: 0.11191563041082953, height: 0.8836538461538461}
- {id: 4, label: LEG_A, length: 0.24504171508568542, volume: 0.24649771761372577,
  height: 0.2572649572649572}
- {id: 5, label: ARM_A, length: 0.1798268985421697, volume: 0.09617503541633872, height: 0.7175824175824176}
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
