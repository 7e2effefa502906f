id: syn-4453
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_B, length: 0.17607275389973073, volume: 0.09093358480398761,
  height: 0.7381275440976932}
- {id: 1, label: LEG_B, length: 0.22506773484211667, volume: 0.2586555301091203, height: 0.26903941829314953}
- {id: 2, label: HEAD, length: 0.07952281083890558, volume: 0.11343122726660382, height: 0.8955223880597014}
- {id: 3, label: UNLABELED, length: 0.013392964858029087, volume: 0.008217701737841844,
  height: 0.7761194029850746}
- {id: 4, label: LOWBODY, length: 0.04639678535945733, volume: 0.0313889263101172,
  height: 0.626865671641791}
- {id: 5, label: BODY, length: 0.0279265312981285, volume: 0.0534824195069379, height: 0.7238805970149254}
- {id: 6, label: LOWBODY, length: 0.04848009806736751, volume: 0.11774215276842247,
  height: 0.6194029850746268}
- {id: 7, label: LEG_A, length: 0.20773808236285818, volume: 0.2408729624141183, height: 0.2839854780153287}
- {id: 8, label: ARM_A, length: 0.15034532558922217, volume: 0.08365889801966861,
  height: 0.7624838769117376}
- {id: 9, label: UNLABELED, length: 0.02505691288418421, volume: 0.001616597063182002,
  height: 0.7898009950248756}
edges:
- [0, 2]
- [0, 3]
- [1, 6]
- [1, 7]
- [2, 3]
- [3, 5]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 8]
- [6, 7]
- [8, 9]
