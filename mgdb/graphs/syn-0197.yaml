id: syn-0197
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.11344993763283252, volume: 0.1003547147502217, height: 0.716609589041096}
- {id: 1, label: LEG_B, length: 0.3121644852824778, volume: 0.256724800472953, height: 0.26900933095096274}
- {id: 2, label: BODY, length: 0.07608636304674139, volume: 0.11557788944723618, height: 0.6647640791476408}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1174627005979481, volume: 0.19967484481229678,
  height: 0.882800608828006}
- {id: 4, label: LEG_A, length: 0.27316842717983064, volume: 0.24386639077741648,
  height: 0.44648624568437467}
- {id: 5, label: ARM_A, length: 0.10766808626016956, volume: 0.08380135973987585,
  height: 0.714041095890411}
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
