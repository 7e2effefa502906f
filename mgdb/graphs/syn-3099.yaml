id: syn-3099
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.2192051942856373, volume: 0.10953268126067381, height: 0.7440671778021177}
- {id: 1, label: LOWARM_A, length: 0.09584912238455974, volume: 0.1953889147647881,
  height: 0.6867469879518072}
- {id: 2, label: HEAD_UPARM, length: 0.10457550737001257, volume: 0.1874708896134141,
  height: 0.891566265060241}
- {id: 3, label: LEG_B, length: 0.325011731179442, volume: 0.2883868964446515, height: 0.2848537005163511}
- {id: 4, label: LEG_A, length: 0.25535844478034836, volume: 0.21922061791647263,
  height: 0.46276013143483025}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
