id: syn-3449
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19474990060187236, volume: 0.11312994905162362,
  height: 0.8041897319005753}
- {id: 1, label: LEG_B, length: 0.2524800491124827, volume: 0.2733411085875637, height: 0.2725517454433117}
- {id: 2, label: LOWBODY, length: 0.0689015868874579, volume: 0.15376588300288505,
  height: 0.6746987951807228}
- {id: 3, label: BODY, length: 0.01594240140316636, volume: 0.015223129335215767,
  height: 0.783132530120482}
- {id: 4, label: HEAD, length: 0.08033286311715448, volume: 0.11902277331041682, height: 0.9031419796834397}
- {id: 5, label: LEG_A, length: 0.20666635331286412, volume: 0.2295132281627893, height: 0.4576400841461082}
- {id: 6, label: ARM_A, length: 0.18092684556500196, volume: 0.09600392854950587,
  height: 0.8059667240390129}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
