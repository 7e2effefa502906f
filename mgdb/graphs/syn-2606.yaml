id: syn-2606
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13208207091562493, volume: 0.078979717271051, height: 0.6803940568475452}
- {id: 1, label: BODY, length: 0.030122016967430228, volume: 0.03237041589838148,
  height: 0.7906976744186046}
- {id: 2, label: HEAD, length: 0.08080156839127216, volume: 0.11954517516902276, height: 0.9123062015503877}
- {id: 3, label: LEG_B, length: 0.2554638234379957, volume: 0.25568531038721576, height: 0.2744484197972569}
- {id: 4, label: LOWBODY, length: 0.07950753658090355, volume: 0.18233968449088303,
  height: 0.6686046511627907}
- {id: 5, label: LEG_A, length: 0.25162413288925106, volume: 0.235300143413235, height: 0.27014772561064787}
- {id: 6, label: ARM_A, length: 0.1703988508175226, volume: 0.09577955337021102, height: 0.7881136950904394}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
