id: syn-3109
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18336188265753223, volume: 0.1243422041798226, height: 0.8998015873015875}
- {id: 1, label: LEG_B, length: 0.2377512802870711, volume: 0.24304615847241018, height: 0.25746031746031744}
- {id: 2, label: BODY, length: 0.0808069617853857, volume: 0.2003458126597504, height: 0.6490299823633158}
- {id: 3, label: HEAD, length: 0.08083209884541118, volume: 0.08825740490151857, height: 0.8743386243386244}
- {id: 4, label: ARM_A, length: 0.18336188265753225, volume: 0.11479476770410466,
  height: 0.8998015873015875}
- {id: 5, label: LEG_A, length: 0.23388589376706748, volume: 0.22921365208239364,
  height: 0.26224248564674096}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
