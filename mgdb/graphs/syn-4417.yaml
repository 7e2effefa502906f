id: syn-4417
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2130
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2130
nodes:
- {id: 0, label: BODY_LEGS, length: 0.14372608333107226, volume: 0.37264397905759156,
  height: 0.6346153846153846}
- {id: 1, label: LEG_A, length: 0.22024694952221566, volume: 0.15680628272251307,
  height: 0.21581196581196577}
- {id: 2, label: LEG_B, length: 0.21045695630167097, volume: 0.16557591623036647,
  height: 0.24999999999999992}
- {id: 3, label: ARM_A, length: 0.1470707960754042, volume: 0.09083769633507852, height: 0.9214046822742473}
- {id: 4, label: UNLABELED, length: 0.01390817915953224, volume: 0.009685863874345547,
  height: 0.8076923076923077}
- {id: 5, label: HEAD, length: 0.0784938476901688, volume: 0.10405759162303663, height: 0.9102564102564104}
- {id: 6, label: ARM_B, length: 0.18609718791993585, volume: 0.10039267015706804,
  height: 0.7084367245657568}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
