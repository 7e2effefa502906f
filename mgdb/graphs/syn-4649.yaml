id: syn-4649
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_B, length: 0.19615217405618773, volume: 0.09876158579328607,
  height: 0.7250644457664088}
- {id: 1, label: LOWBODY, length: 0.08326765118202582, volume: 0.18973440299088712,
  height: 0.5980392156862746}
- {id: 2, label: LEG_B, length: 0.22973739583559458, volume: 0.24659241373938778,
  height: 0.23508043591074226}
- {id: 3, label: BODY, length: 0.01924509411177027, volume: 0.02149700132409066, height: 0.7154471544715446}
- {id: 4, label: LEG_A, length: 0.2117235872470562, volume: 0.2374795544824363, height: 0.2810826888756693}
- {id: 5, label: HEAD, length: 0.0781625934014236, volume: 0.12415297141521925, height: 0.823170731707317}
- {id: 6, label: ARM_A, length: 0.1817115041659419, volume: 0.08178207025469272, height: 0.8765705838876571}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
