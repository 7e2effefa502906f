id: syn-4269
topology: ARM*2+BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.1498844729377837, volume: 0.10519360380599974, height: 0.6810958904109589}
- {id: 1, label: LEG_B, length: 0.25567368325284495, volume: 0.2361569974890974, height: 0.300065231572081}
- {id: 2, label: BODY, length: 0.10226541989315716, volume: 0.18422095942910002, height: 0.8896051571313456}
- {id: 3, label: LOWBODY, length: 0.07822712125233623, volume: 0.12012686665785648,
  height: 0.665362035225049}
- {id: 4, label: LEG_A, length: 0.2813555919344447, volume: 0.24395401083652699, height: 0.26348003497522576}
- {id: 5, label: ARM_A, length: 0.13259371072943327, volume: 0.11034756178141931,
  height: 0.6678082191780821}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
