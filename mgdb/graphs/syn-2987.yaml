id: syn-2987
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1755092959482435, volume: 0.09308510638297873, height: 0.684581043956044}
- {id: 1, label: HEAD, length: 0.08263722053077731, volume: 0.11421394799054374, height: 0.8286401098901099}
- {id: 2, label: LEG_B, length: 0.2363656181333913, volume: 0.2273936170212766, height: 0.24801587301587302}
- {id: 3, label: BODY, length: 0.09220827648741177, volume: 0.23197399527186763, height: 0.6158665895508}
- {id: 4, label: ARM_A, length: 0.18712567141261452, volume: 0.11162825059101655,
  height: 0.883756868131868}
- {id: 5, label: LEG_A, length: 0.2261539174875615, volume: 0.22170508274231682, height: 0.24340285564775363}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
