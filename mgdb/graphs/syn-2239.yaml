id: syn-2239
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.15406948102896026, volume: 0.0997192077104045, height: 0.8094527363184081}
- {id: 1, label: LEG_B, length: 0.19737698914517676, volume: 0.23434772710025045,
  height: 0.2765339966832504}
- {id: 2, label: BODY, length: 0.07464035400716194, volume: 0.037565454959398954,
  height: 0.6985074626865674}
- {id: 3, label: LOWBODY, length: 0.07203362130317219, volume: 0.15056537906959097,
  height: 0.6129353233830845}
- {id: 4, label: HEAD, length: 0.1386118320169384, volume: 0.14578432116566747, height: 0.9034825870646771}
- {id: 5, label: LEG_A, length: 0.20958114156110424, volume: 0.2335129392122638, height: 0.26972281449893387}
- {id: 6, label: ARM_A, length: 0.15368658093748608, volume: 0.09850497078242391,
  height: 0.806965174129353}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
