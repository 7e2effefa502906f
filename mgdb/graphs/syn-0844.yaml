id: syn-0844
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1616834576598863, volume: 0.1005422704240377, height: 0.8363715277777778}
- {id: 1, label: LEG_B, length: 0.18807508851452048, volume: 0.22339763534536403,
  height: 0.46381578947368435}
- {id: 2, label: BODY, length: 0.06644132088730627, volume: 0.04160369810649835, height: 0.7462962962962963}
- {id: 3, label: LOWBODY, length: 0.05882534610360402, volume: 0.11556582807360653,
  height: 0.6816239316239318}
- {id: 4, label: HEAD, length: 0.13514679359395002, volume: 0.14685749844430615, height: 0.9267241379310346}
- {id: 5, label: LEG_A, length: 0.22814453558084685, volume: 0.27451329007022846,
  height: 0.29255319148936165}
- {id: 6, label: ARM_A, length: 0.16168345765988626, volume: 0.09751977953595874,
  height: 0.8368055555555557}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
