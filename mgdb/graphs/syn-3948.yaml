id: syn-3948
topology: BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3330
nodes:
- {id: 0, label: LEG_A, length: 0.08668497924726483, volume: 0.12958701707642, height: 0.49324324324324326}
- {id: 1, label: LEG_B, length: 0.22589660603459036, volume: 0.08719874046263776,
  height: 0.21114864864864868}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.25417698147427964, volume: 0.5269468329901901,
  height: 0.7837837837837838}
- {id: 3, label: BODY, length: 0.026058203292637118, volume: 0.021678575753905777,
  height: 0.5574324324324325}
- {id: 4, label: LEG_A, length: 0.0937853279662463, volume: 0.043841588954826205,
  height: 0.4752252252252252}
- {id: 5, label: LEG_B, length: 0.3133979019849817, volume: 0.19074724476202007, height: 0.25184275184275184}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 4]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
