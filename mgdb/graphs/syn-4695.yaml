id: syn-4695
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_B, length: 0.1857517924141136, volume: 0.09853587115666179, height: 0.9001644350481558}
- {id: 1, label: BODY_LEGS, length: 0.14942311046153428, volume: 0.3975109809663251,
  height: 0.5815203800950236}
- {id: 2, label: LEG_B, length: 0.19890865843817712, volume: 0.1312591508052709, height: 0.1871988267337105}
- {id: 3, label: BODY, length: 0.018153286236687095, volume: 0.028696925329428993,
  height: 0.7781007751937985}
- {id: 4, label: HEAD, length: 0.07193558300981508, volume: 0.11259150805270866, height: 0.877906976744186}
- {id: 5, label: LEG_A, length: 0.18700572645278796, volume: 0.14319180087847733,
  height: 0.1877360365732459}
- {id: 6, label: ARM_A, length: 0.1888218429868849, volume: 0.08821376281112739, height: 0.9069767441860467}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
