id: syn-0865
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.026458268475459817, volume: 0.0003458113599031728,
  height: 0.986111111111111}
- {id: 1, label: ARM_A, length: 0.2124303755829341, volume: 0.13452061900233422, height: 0.7937908496732026}
- {id: 2, label: UNLABELED, length: 0.013335785996640401, volume: 0.0005187170398547592,
  height: 0.9777777777777777}
- {id: 3, label: LEG_B, length: 0.2367239336858887, volume: 0.2287542145759488, height: 0.21754850088183422}
- {id: 4, label: BODY, length: 0.08127743262919924, volume: 0.19132013486643037, height: 0.5328395061728395}
- {id: 5, label: LEG_A, length: 0.23897838162233281, volume: 0.22866776173597303,
  height: 0.2122308354866494}
- {id: 6, label: HEAD_UPARM, length: 0.19079582200754497, volume: 0.21587274141955562,
  height: 0.7763888888888888}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
