id: syn-3778
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 840
nodes:
- {id: 0, label: LOWARM_A, length: 0.10860395423071749, volume: 0.06745362563237774,
  height: 0.5949999999999999}
- {id: 1, label: LEG_B, length: 0.23272850085081367, volume: 0.15475418342197433,
  height: 0.19684210526315785}
- {id: 2, label: BODY_LEGS, length: 0.07678037346020379, volume: 0.18069788558827346,
  height: 0.5133333333333333}
- {id: 3, label: BODY, length: 0.0934209633152584, volume: 0.17291477493838373, height: 0.6805925925925925}
- {id: 4, label: LEG_A, length: 0.23283728057869357, volume: 0.15112206511869244,
  height: 0.2028828828828829}
- {id: 5, label: HEAD_UPARM, length: 0.10537662337818185, volume: 0.17914126345829554,
  height: 0.8930718954248366}
- {id: 6, label: ARM_A, length: 0.15025230418613106, volume: 0.09391620184200286,
  height: 0.7134391534391537}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
