id: syn-4314
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 450
nodes:
- {id: 0, label: HEAD, length: 0.09226363368877798, volume: 0.13237391417088032, height: 0.9004694835680753}
- {id: 1, label: ARM_B, length: 0.15650241139151122, volume: 0.10216517567742772,
  height: 0.7188515709642471}
- {id: 2, label: ARM_A, length: 0.1414894270072408, volume: 0.10670296901335408, height: 0.6914212548015365}
- {id: 3, label: BODY, length: 0.11075524415471415, volume: 0.22611175936730193, height: 0.6628003314001657}
- {id: 4, label: LEG_A, length: 0.25334496098444603, volume: 0.20446000259302474,
  height: 0.26257545271629784}
- {id: 5, label: LEG_B, length: 0.24564432277330983, volume: 0.22818617917801112,
  height: 0.24967989756722148}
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
