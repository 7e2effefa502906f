id: syn-3026
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18751933120866557, volume: 0.10407337859309548,
  height: 0.7894736842105263}
- {id: 1, label: LEG_B, length: 0.21617401360711735, volume: 0.2595695507727864, height: 0.25026833631484785}
- {id: 2, label: LOWBODY, length: 0.04665074053900753, volume: 0.057417304636718194,
  height: 0.5153846153846153}
- {id: 3, label: BODY, length: 0.05590713757332664, volume: 0.10855120612451251, height: 0.5928571428571429}
- {id: 4, label: HEAD, length: 0.08195731369993184, volume: 0.11577350859453996, height: 0.8607287449392711}
- {id: 5, label: LEG_A, length: 0.22427213216328543, volume: 0.25184168712985705,
  height: 0.24353146853146848}
- {id: 6, label: ARM_A, length: 0.18751933120866557, volume: 0.10277336414849055,
  height: 0.7894736842105263}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
