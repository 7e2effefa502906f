id: syn-4163
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 930
nodes:
- {id: 0, label: LEG_A, length: 0.23833526646652545, volume: 0.2473800330943188, height: 0.2619047619047618}
- {id: 1, label: ARM_C, length: 0.3526889885830621, volume: 0.19153337010479868, height: 0.8626415094339622}
- {id: 2, label: LEG_B, length: 0.23983574768946114, volume: 0.2320739106453392, height: 0.24878787878787875}
- {id: 3, label: LOWBODY, length: 0.07945606222024422, volume: 0.1900165471594043,
  height: 0.6266666666666666}
- {id: 4, label: BODY, length: 0.013757741724925223, volume: 0.012824048538334252,
  height: 0.7333333333333333}
- {id: 5, label: HEAD, length: 0.07592619331578201, volume: 0.12617209045780473, height: 0.8333333333333335}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [4, 5]
