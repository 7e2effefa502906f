id: syn-4688
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1365
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1365
nodes:
- {id: 0, label: ARM_A, length: 0.17976326594940337, volume: 0.08437665983762045,
  height: 0.8012900540990429}
- {id: 1, label: HEAD, length: 0.07436274846753062, volume: 0.1206464830412019, height: 0.825374531835206}
- {id: 2, label: BODY, length: 0.03056083886694454, volume: 0.037332119280673794,
  height: 0.7078651685393258}
- {id: 3, label: LOWBODY, length: 0.07097652624428476, volume: 0.16131724713559448,
  height: 0.5960049937578028}
- {id: 4, label: LEG_A, length: 0.24211429816963967, volume: 0.23203581455345623,
  height: 0.2535112359550562}
- {id: 5, label: ARM_B, length: 0.17850573548831303, volume: 0.11510736778207754,
  height: 0.8361139484734991}
- {id: 6, label: LEG_B, length: 0.22371658681388415, volume: 0.2491843083693755, height: 0.2478789268516395}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
