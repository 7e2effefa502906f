id: syn-1428
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.222751429874252, volume: 0.09775661110414838, height: 0.712962962962963}
- {id: 1, label: BODY_LEGS, length: 0.44794881772397216, volume: 0.7035969419726782,
  height: 0.37064777327935217}
- {id: 2, label: HEAD, length: 0.10521649404688722, volume: 0.11129214187241508, height: 0.907017543859649}
- {id: 3, label: ARM_A, length: 0.22408325835488854, volume: 0.08735430505075824,
  height: 0.7189849624060151}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
