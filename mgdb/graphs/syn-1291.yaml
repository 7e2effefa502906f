id: syn-1291
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1889369971183429, volume: 0.09768637532133675, height: 0.8249701314217445}
- {id: 1, label: LEG_B, length: 0.23698779058383176, volume: 0.2425923420376133, height: 0.21790651744568793}
- {id: 2, label: BODY, length: 0.08250373874058943, volume: 0.21864429711811662, height: 0.5651135005973715}
- {id: 3, label: HEAD, length: 0.0690824975616458, volume: 0.11446353673386551, height: 0.7519713261648744}
- {id: 4, label: LEG_A, length: 0.23355197887724718, volume: 0.2320389663103775, height: 0.21790651744568793}
- {id: 5, label: ARM_A, length: 0.1889369971183429, volume: 0.09457448247869028, height: 0.8249701314217445}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
