id: syn-4665
topology: ARM*2+BODY+HEAD+LEG*2/c1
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
- {id: 0, label: LEG_A, length: 0.19500569161190767, volume: 0.19991462720546385,
  height: 0.3208700764256319}
- {id: 1, label: LEG_B, length: 0.09676949217582953, volume: 0.03720830961866819,
  height: 0.056790123456790124}
- {id: 2, label: LEG_A, length: 0.13996075741161082, volume: 0.14612976664769492,
  height: 0.3274544385655497}
- {id: 3, label: ARM_A, length: 0.18474313886734883, volume: 0.10116676152532726,
  height: 0.727085671530116}
- {id: 4, label: BODY, length: 0.12964348248765753, volume: 0.300796812749004, height: 0.6426015387368045}
- {id: 5, label: HEAD, length: 0.08657442823957927, volume: 0.11525327262379055, height: 0.911764705882353}
- {id: 6, label: ARM_B, length: 0.16730300920606636, volume: 0.09953044963005123,
  height: 0.7114197530864198}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
