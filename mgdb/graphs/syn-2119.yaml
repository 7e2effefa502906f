id: syn-2119
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17415574491455293, volume: 0.08046237533998186,
  height: 0.9139784946236563}
- {id: 1, label: LEG_B, length: 0.2494676286528709, volume: 0.23133877304321546, height: 0.2824582824582825}
- {id: 2, label: BODY, length: 0.03863625121972675, volume: 0.04540646721063765, height: 0.7948717948717948}
- {id: 3, label: HEAD, length: 0.06796378047915934, volume: 0.1199002719854941, height: 0.9166666666666666}
- {id: 4, label: LOWBODY, length: 0.08657263830300714, volume: 0.21418857660924748,
  height: 0.6533433886375063}
- {id: 5, label: ARM_A, length: 0.13840237951009907, volume: 0.09557268056814748,
  height: 0.7751068376068376}
- {id: 6, label: LEG_A, length: 0.2448015769205839, volume: 0.2131308552432759, height: 0.25204384986993666}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
