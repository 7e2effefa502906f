id: syn-4056
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2130
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2130
nodes:
- {id: 0, label: ARM_B, length: 0.15140245719514073, volume: 0.08718592964824119,
  height: 0.7536375661375662}
- {id: 1, label: BODY, length: 0.07750492925204504, volume: 0.16105527638190953, height: 0.5372427983539095}
- {id: 2, label: LEG_B, length: 0.2524866695247258, volume: 0.26457286432160804, height: 0.21961591220850482}
- {id: 3, label: HEAD, length: 0.098599262911367, volume: 0.11821608040201004, height: 0.8420781893004116}
- {id: 4, label: LOWBODY, length: 0.04381449054307899, volume: 0.07261306532663316,
  height: 0.4483024691358026}
- {id: 5, label: ARM_A, length: 0.15905775442030912, volume: 0.09547738693467336,
  height: 0.7736270753512131}
- {id: 6, label: LEG_A, length: 0.21713443615333328, volume: 0.2008793969849246, height: 0.208641975308642}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
