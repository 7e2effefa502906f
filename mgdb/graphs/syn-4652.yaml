id: syn-4652
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:1005
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 1005
nodes:
- {id: 0, label: ARM_A, length: 0.17837540347942757, volume: 0.09831254585473223,
  height: 0.6950254047028241}
- {id: 1, label: LEG_A, length: 0.20446925731808038, volume: 0.24878943506969922,
  height: 0.37262583095916435}
- {id: 2, label: HEAD, length: 0.0811381622427161, volume: 0.11518708730741015, height: 0.9027014652014651}
- {id: 3, label: LEG_B, length: 0.2461320852964092, volume: 0.2524578136463683, height: 0.2604221175649747}
- {id: 4, label: LOWBODY, length: 0.08212992057873435, volume: 0.17710931768158478,
  height: 0.6738018925518926}
- {id: 5, label: BODY, length: 0.054185245166642276, volume: 0.027512839325018346,
  height: 0.7785917785917785}
- {id: 6, label: ARM_B, length: 0.1535699259179901, volume: 0.0806309611151871, height: 0.7029444914060298}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
