id: syn-4186
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.1533554160918897, volume: 0.08157414646859526, height: 0.8135521885521885}
- {id: 1, label: HEAD, length: 0.07124795845211866, volume: 0.10542090174615584, height: 0.9162457912457911}
- {id: 2, label: BODY, length: 0.02026439565447656, volume: 0.02332551472504561, height: 0.7979797979797979}
- {id: 3, label: LEG_B, length: 0.21188420141128822, volume: 0.17865519937451133,
  height: 0.3207792207792208}
- {id: 4, label: LOWBODY, length: 0.12165165149686016, volume: 0.33072713057075837,
  height: 0.627410468319559}
- {id: 5, label: ARM_A, length: 0.21788184042343978, volume: 0.10424811050299712,
  height: 0.6590909090909091}
- {id: 6, label: LEG_A, length: 0.203714536469927, volume: 0.17604899661193638, height: 0.2210338680926916}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
