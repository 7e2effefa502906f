id: syn-4191
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.17242374173525796, volume: 0.08944954128440366,
  height: 0.7651028806584362}
- {id: 1, label: BODY, length: 0.08122603416895677, volume: 0.20183486238532106, height: 0.6933333333333334}
- {id: 2, label: UNLABELED, length: 0.015043761566491, volume: 0.009174311926605503,
  height: 0.8148148148148149}
- {id: 3, label: HEAD, length: 0.06839344216350994, volume: 0.11225040474905558, height: 0.9193162393162392}
- {id: 4, label: ARM_A, length: 0.1730339476507161, volume: 0.09997301672962762, height: 0.745679012345679}
- {id: 5, label: LEG_B, length: 0.21809332911975798, volume: 0.2529681597409606, height: 0.4234234234234235}
- {id: 6, label: LEG_A, length: 0.27178574359531027, volume: 0.23434970318402587,
  height: 0.2933333333333333}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
