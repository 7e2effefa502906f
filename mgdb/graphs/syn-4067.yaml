id: syn-4067
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2460
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2460
nodes:
- {id: 0, label: LEG_B, length: 0.27049291223811145, volume: 0.22194071446668354,
  height: 0.24765190722637512}
- {id: 1, label: LEG_A, length: 0.2693114601604594, volume: 0.2613377248543197, height: 0.2771294021294021}
- {id: 2, label: LOWBODY, length: 0.0678028841267235, volume: 0.13567266278185963,
  height: 0.641141141141141}
- {id: 3, label: BODY, length: 0.04379498948534345, volume: 0.048897897137066125,
  height: 0.7567567567567567}
- {id: 4, label: ARM_A, length: 0.11230017352873788, volume: 0.09538890296427666,
  height: 0.6558028616852145}
- {id: 5, label: ARM_B, length: 0.1503517427462069, volume: 0.09120851279452749, height: 0.6424549549549549}
- {id: 6, label: HEAD_UPARM, length: 0.08594583771441756, volume: 0.14555358500126678,
  height: 0.8986486486486486}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
