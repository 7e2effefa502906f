id: syn-0885
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_A, length: 0.19532125237574174, volume: 0.19560697821567385,
  height: 0.48123021257349613}
- {id: 1, label: LOWBODY, length: 0.06462944031168551, volume: 0.14534936274066707,
  height: 0.6948590381426202}
- {id: 2, label: BODY_LEGS, length: 0.2785658507452809, volume: 0.2987435596131248,
  height: 0.2692786069651742}
- {id: 3, label: BODY, length: 0.020529039306328056, volume: 0.026032721684895597,
  height: 0.8121890547263682}
- {id: 4, label: ARM_B, length: 0.19201522753359843, volume: 0.11136219831872005,
  height: 0.920242537313433}
- {id: 5, label: HEAD, length: 0.06804645345096051, volume: 0.11470667992407121, height: 0.9179104477611941}
- {id: 6, label: ARM_A, length: 0.18089273627640481, volume: 0.10819849950284731,
  height: 0.8118781094527364}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
