id: syn-4560
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_A, length: 0.22405900260645326, volume: 0.21197158697158697,
  height: 0.26747311827956993}
- {id: 1, label: BODY, length: 0.08756521552729797, volume: 0.16484753984753986, height: 0.6457816377171215}
- {id: 2, label: ARM_A, length: 0.14591691967442658, volume: 0.08523908523908523,
  height: 0.6568548387096774}
- {id: 3, label: HEAD_UPARM, length: 0.11672326740102403, volume: 0.19135481635481635,
  height: 0.8785282258064516}
- {id: 4, label: LEG_B, length: 0.24483863728467153, volume: 0.22695772695772695,
  height: 0.27419354838709675}
- {id: 5, label: ARM_B, length: 0.1808969575061267, volume: 0.11962924462924462, height: 0.6209677419354839}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
