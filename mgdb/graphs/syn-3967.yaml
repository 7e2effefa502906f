id: syn-3967
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3780
nodes:
- {id: 0, label: LEG_B, length: 0.14992001039051198, volume: 0.08924059050405639,
  height: 0.15211754537597236}
- {id: 1, label: BODY_LEGS, length: 0.2133788072407697, volume: 0.49833754488628806,
  height: 0.48907615480649175}
- {id: 2, label: ARM_B, length: 0.2070050130547946, volume: 0.102008245777364, height: 0.832452081956378}
- {id: 3, label: LEG_A, length: 0.16292451261367694, volume: 0.09469344327703151,
  height: 0.1314606741573033}
- {id: 4, label: HEAD, length: 0.09048682255409864, volume: 0.11677084718712595, height: 0.7857677902621721}
- {id: 5, label: ARM_A, length: 0.17628483414614826, volume: 0.09894932836813405,
  height: 0.8061797752808989}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
