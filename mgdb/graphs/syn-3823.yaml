id: syn-3823
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2250
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2250
nodes:
- {id: 0, label: BODY_ARM, length: 0.103119179494936, volume: 0.2575890068707058,
  height: 0.6713824770414495}
- {id: 1, label: LEG_B, length: 0.30127983000826075, volume: 0.24597126795752652,
  height: 0.2798276326420684}
- {id: 2, label: HEAD_UPARM, length: 0.1124269808376697, volume: 0.168894440974391,
  height: 0.8921706516643226}
- {id: 3, label: LEG_A, length: 0.2961384618600961, volume: 0.23697688944409742, height: 0.2732067510548523}
- {id: 4, label: ARM_A, length: 0.05426096808500451, volume: 0.07120549656464709,
  height: 0.7647679324894514}
- {id: 5, label: UNLABELED, length: 0.049828921081431235, volume: 0.004372267332916927,
  height: 0.7120253164556962}
- {id: 6, label: LOWARM_A, length: 0.08294565863260177, volume: 0.014990630855715177,
  height: 0.6341285296981499}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
