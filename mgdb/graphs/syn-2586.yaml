id: syn-2586
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.025110367990672927, volume: 0.0014213863984255412,
  height: 0.5560975609756097}
- {id: 1, label: ARM_B, length: 0.163361947311211, volume: 0.09228077848239667, height: 0.7061193379790941}
- {id: 2, label: LEG_B, length: 0.24947717294430727, volume: 0.26394052044609667,
  height: 0.2805742951046532}
- {id: 3, label: HEAD, length: 0.08858675090285009, volume: 0.10933741526350318, height: 0.8958333333333335}
- {id: 4, label: BODY, length: 0.0878820387682839, volume: 0.19921277061010279, height: 0.6711501673840269}
- {id: 5, label: ARM_A, length: 0.16869110721088476, volume: 0.10168379619505795,
  height: 0.7448486122792262}
- {id: 6, label: LEG_A, length: 0.2168906148717902, volume: 0.23212333260441723, height: 0.4553748870822043}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
