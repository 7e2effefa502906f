id: syn-1303
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.1232433473870144, volume: 0.10089251067132324, height: 0.7224880382775121}
- {id: 1, label: LEG_B, length: 0.28255003957748964, volume: 0.22959513646358817,
  height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08557948058318983, volume: 0.1587116802483508, height: 0.6632034632034631}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.10198536030581207, volume: 0.19583495020049152,
  height: 0.8888888888888887}
- {id: 4, label: LEG_A, length: 0.2784536735525366, volume: 0.22105807786832235, height: 0.2631857937980387}
- {id: 5, label: ARM_A, length: 0.12818809859395738, volume: 0.09390764454792394,
  height: 0.7220779220779221}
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
