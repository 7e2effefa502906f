id: syn-4545
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_B, length: 0.1546283300522861, volume: 0.10296204327775807, height: 0.7827113840340105}
- {id: 1, label: LOWBODY, length: 0.08633501376469052, volume: 0.19262149698474637,
  height: 0.6575342465753424}
- {id: 2, label: LEG_B, length: 0.23143307451192244, volume: 0.22374955658034765,
  height: 0.2746097483274928}
- {id: 3, label: BODY, length: 0.013834149793603217, volume: 0.013834693153600568,
  height: 0.7671232876712328}
- {id: 4, label: HEAD, length: 0.08407499705215425, volume: 0.1308087974459028, height: 0.8904109589041096}
- {id: 5, label: LEG_A, length: 0.2288392126938561, volume: 0.23545583540262505, height: 0.30734106076571827}
- {id: 6, label: ARM_A, length: 0.2008552221314874, volume: 0.10056757715501952, height: 0.8450342465753425}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
