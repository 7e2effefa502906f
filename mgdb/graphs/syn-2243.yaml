id: syn-2243
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.031120483259299524, volume: 0.00343957807842238,
  height: 0.859073359073359}
- {id: 1, label: ARM_B, length: 0.14952196610489718, volume: 0.10991362837269739,
  height: 0.8590090090090091}
- {id: 2, label: UNLABELED, length: 0.023220194286821004, volume: 0.001070090957731407,
  height: 0.8648648648648649}
- {id: 3, label: LEG_B, length: 0.22291931929096132, volume: 0.24780249178323013,
  height: 0.42221489782465393}
- {id: 4, label: LOWBODY, length: 0.07437212810250628, volume: 0.1586792020178858,
  height: 0.6824324324324325}
- {id: 5, label: BODY, length: 0.01117269581154572, volume: 0.015210578613467859,
  height: 0.7837837837837838}
- {id: 6, label: HEAD, length: 0.07359729769148923, volume: 0.13215623327982878, height: 0.8986486486486487}
- {id: 7, label: LEG_A, length: 0.21811356077394048, volume: 0.24222273178934492,
  height: 0.2908220720720721}
- {id: 8, label: ARM_A, length: 0.1416216771324187, volume: 0.08560727661851257, height: 0.8648648648648652}
- {id: 9, label: UNLABELED, length: 0.023220194286820997, volume: 0.0014522662997783385,
  height: 0.8648648648648649}
- {id: 10, label: UNLABELED, length: 0.03112048325929952, volume: 0.002445922189100359,
  height: 0.8571428571428571}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
