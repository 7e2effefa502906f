id: syn-3887
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1380
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1380
nodes:
- {id: 0, label: LEG_B, length: 0.24047605524250235, volume: 0.22117587172308475,
  height: 0.29744651483781914}
- {id: 1, label: LOWBODY, length: 0.08527815516587152, volume: 0.2360651565283787,
  height: 0.7619047619047619}
- {id: 2, label: LEG_A, length: 0.2155590462031844, volume: 0.19928735047085772, height: 0.44403744403744405}
- {id: 3, label: BODY, length: 0.025987172456637505, volume: 0.039195724102825145,
  height: 0.8952380952380952}
- {id: 4, label: ARM_A, length: 0.17683235975582126, volume: 0.11504199541868158,
  height: 0.8291005291005292}
- {id: 5, label: ARM_B, length: 0.18913472273760185, volume: 0.08348180198523797,
  height: 0.8859126984126984}
- {id: 6, label: HEAD, length: 0.06673248843838098, volume: 0.10575209977093407, height: 0.9743589743589743}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
