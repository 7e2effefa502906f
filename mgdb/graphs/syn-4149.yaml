id: syn-4149
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_B, length: 0.20062672307172244, volume: 0.08788317326667544,
  height: 0.7698198198198198}
- {id: 1, label: BODY, length: 0.024960404694931587, volume: 0.03275884752006315,
  height: 0.7391666666666665}
- {id: 2, label: HEAD, length: 0.0691462133559232, volume: 0.11616892514142876, height: 0.8496794871794869}
- {id: 3, label: BODY_LEGS, length: 0.125183302381509, volume: 0.3348243652151033,
  height: 0.5746376811594204}
- {id: 4, label: LEG_B, length: 0.19303123946030254, volume: 0.1539271148533088, height: 0.21261904761904762}
- {id: 5, label: ARM_A, length: 0.19320186164558945, volume: 0.12274700697276675,
  height: 0.8604166666666668}
- {id: 6, label: LEG_A, length: 0.19385025539002185, volume: 0.15169056703065387,
  height: 0.23684895833333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
