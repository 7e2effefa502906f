id: syn-3428
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1748909843519202, volume: 0.11938884282837853, height: 0.6724899598393576}
- {id: 1, label: LEG_B, length: 0.15152124442717688, volume: 0.08610683406372141,
  height: 0.40490533562822717}
- {id: 2, label: LEG_A, length: 0.06623827982886703, volume: 0.10316238303920405,
  height: 0.560086499845536}
- {id: 3, label: BODY, length: 0.07367761402928572, volume: 0.13703659836550988, height: 0.675368139223561}
- {id: 4, label: HEAD_UPARM, length: 0.0957831514344561, volume: 0.14828852303683523,
  height: 0.8965863453815262}
- {id: 5, label: LEG_A, length: 0.272475736542909, volume: 0.29178017292431596, height: 0.28343001636174325}
- {id: 6, label: ARM_A, length: 0.16541298938538504, volume: 0.1142366457420348, height: 0.7073120066472787}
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
