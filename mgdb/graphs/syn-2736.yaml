id: syn-2736
topology: ARM*2+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.16803246718525874, volume: 0.12749523522921055,
  height: 0.2047697368421052}
- {id: 1, label: LOWBODY, length: 0.07686886724649873, volume: 0.07443073527936603,
  height: 0.48388671875}
- {id: 2, label: LEG_A, length: 0.02536351996470816, volume: 0.05125890259805396,
  height: 0.4177083333333333}
- {id: 3, label: ARM_B, length: 0.17871878005257566, volume: 0.13893068512388404,
  height: 0.6699404761904763}
- {id: 4, label: LOWBODY, length: 0.019741339313424987, volume: 0.026783027384893167,
  height: 0.46549479166666663}
- {id: 5, label: BODY, length: 0.05702145156438423, volume: 0.12167719931788543, height: 0.6021205357142858}
- {id: 6, label: HEAD, length: 0.07427084088121268, volume: 0.1120473467750025, height: 0.8663194444444445}
- {id: 7, label: LOWBODY, length: 0.019741339313424994, volume: 0.019159394121777508,
  height: 0.46549479166666663}
- {id: 8, label: ARM_A, length: 0.1787187800525756, volume: 0.1409369044036513, height: 0.6699404761904761}
- {id: 9, label: LEG_A, length: 0.20152261442593614, volume: 0.18728056976627544,
  height: 0.22495039682539683}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
