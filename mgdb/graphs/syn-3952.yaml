id: syn-3952
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3450
nodes:
- {id: 0, label: ARM_A, length: 0.1623087054979092, volume: 0.09242287337033692, height: 0.6733333333333333}
- {id: 1, label: HEAD, length: 0.10233127754435725, volume: 0.13450367884342326, height: 0.9066666666666666}
- {id: 2, label: BODY_ARM, length: 0.1327247760475076, volume: 0.28152833354847034,
  height: 0.6928654970760236}
- {id: 3, label: LEG_B, length: 0.3098455720564842, volume: 0.22447398993158643, height: 0.25654846335697384}
- {id: 4, label: LEG_A, length: 0.2927896688537417, volume: 0.26707112430618307, height: 0.31450292397660806}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
