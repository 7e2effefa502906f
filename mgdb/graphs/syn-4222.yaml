id: syn-4222
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_A, length: 0.13616487531623048, volume: 0.08906982482112016,
  height: 0.662001287001287}
- {id: 1, label: BODY_ARM, length: 0.16430200759852265, volume: 0.15877128053293857,
  height: 0.8218918918918918}
- {id: 2, label: HEAD, length: 0.08967131216863652, volume: 0.12706637058968664, height: 0.8992820945945946}
- {id: 3, label: BODY, length: 0.11161845326413386, volume: 0.26683937823834203, height: 0.6694819819819817}
- {id: 4, label: LEG_A, length: 0.26632945040699074, volume: 0.1902294596595115, height: 0.2647420147420147}
- {id: 5, label: LEG_B, length: 0.2319139012454857, volume: 0.1680236861584012, height: 0.3162892622352082}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
