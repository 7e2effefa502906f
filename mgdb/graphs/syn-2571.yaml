id: syn-2571
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20172079669167742, volume: 0.10259190977117448,
  height: 0.9164552948636651}
- {id: 1, label: LEG_B, length: 0.2450366647050919, volume: 0.2558290857824531, height: 0.3132530120481928}
- {id: 2, label: BODY, length: 0.08531844625729781, volume: 0.2043162346817048, height: 0.6817269076305221}
- {id: 3, label: LEG_A, length: 0.2499907283227707, volume: 0.23977876586053573, height: 0.27309236947791166}
- {id: 4, label: HEAD, length: 0.07399078475705262, volume: 0.11679861186422298, height: 0.9085090361445785}
- {id: 5, label: ARM_A, length: 0.14394257926610968, volume: 0.0806853920399089, height: 0.8016202742002493}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
