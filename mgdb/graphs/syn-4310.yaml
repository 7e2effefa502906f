id: syn-4310
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.15747202725125506, volume: 0.08375800339736052,
  height: 0.6793139293139293}
- {id: 1, label: HEAD_UPARM, length: 0.10703508130243694, volume: 0.16882268391480465,
  height: 0.891891891891892}
- {id: 2, label: BODY_UPARM, length: 0.07908948032754, volume: 0.15941460865020254,
  height: 0.7027027027027027}
- {id: 3, label: BODY, length: 0.02817029074050549, volume: 0.05723245785966288, height: 0.5878378378378378}
- {id: 4, label: ARM_B, length: 0.117633220030039, volume: 0.07238991245263296, height: 0.6223328591749644}
- {id: 5, label: LEG_A, length: 0.25977974125128356, volume: 0.23258852737488567,
  height: 0.2594594594594594}
- {id: 6, label: LEG_B, length: 0.25082015909693983, volume: 0.22579380635045082,
  height: 0.28281853281853275}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
