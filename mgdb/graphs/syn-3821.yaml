id: syn-3821
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2190
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2190
nodes:
- {id: 0, label: ARM_B, length: 0.151578205738148, volume: 0.11594766161419874, height: 0.6882829771554902}
- {id: 1, label: LEG_B, length: 0.24540894563574803, volume: 0.2657079932633761, height: 0.31355932203389825}
- {id: 2, label: HEAD, length: 0.10276430395317025, volume: 0.1361575333592434, height: 0.8813559322033897}
- {id: 3, label: BODY, length: 0.017867128111140412, volume: 0.013473247830029797,
  height: 0.7457627118644067}
- {id: 4, label: LOWBODY, length: 0.06327181470107017, volume: 0.11646586345381527,
  height: 0.6741996233521657}
- {id: 5, label: LEG_A, length: 0.27130716456583903, volume: 0.2658375437232802, height: 0.2822033898305085}
- {id: 6, label: ARM_A, length: 0.14780243729488407, volume: 0.08641015675605648,
  height: 0.7170228445099482}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
