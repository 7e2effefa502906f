id: syn-4063
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2160
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2160
nodes:
- {id: 0, label: LEG_B, length: 0.2070819029016068, volume: 0.1700138941518252, height: 0.21011513157894726}
- {id: 1, label: ARM_B, length: 0.16990481516342892, volume: 0.09005936592143489,
  height: 0.7985677083333333}
- {id: 2, label: BODY_LEGS, length: 0.14465486473412384, volume: 0.3944676013641531,
  height: 0.5031550480769231}
- {id: 3, label: HEAD, length: 0.09037117310668073, volume: 0.10496400151572567, height: 0.8430606617647061}
- {id: 4, label: LEG_A, length: 0.2059796957586059, volume: 0.15675129468232918, height: 0.22309027777777782}
- {id: 5, label: ARM_A, length: 0.18200754833555383, volume: 0.08374384236453203,
  height: 0.8409423828124998}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
