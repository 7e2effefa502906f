id: syn-3406
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16912683946289128, volume: 0.11010950450722971,
  height: 0.8333333333333333}
- {id: 1, label: LEG_B, length: 0.23454184409803547, volume: 0.24030491862786618,
  height: 0.24263674614305755}
- {id: 2, label: BODY, length: 0.08007557056435861, volume: 0.18143868352592413, height: 0.5705249841872234}
- {id: 3, label: HEAD, length: 0.09445329969356679, volume: 0.11984996067517695, height: 0.7736276174306734}
- {id: 4, label: LEG_A, length: 0.2526756067182567, volume: 0.23945792243934902, height: 0.2182163187855787}
- {id: 5, label: ARM_A, length: 0.16912683946289128, volume: 0.108839010224454, height: 0.8333333333333333}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
