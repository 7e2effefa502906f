id: syn-0201
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: head_on_shoulder_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
nodes:
- {id: 0, label: ARM_A, length: 0.18007530376412934, volume: 0.11323388933793814,
  height: 0.8176470588235294}
- {id: 1, label: LEG_B, length: 0.25498133615084356, volume: 0.2425600705415534, height: 0.2773584905660377}
- {id: 2, label: BODY, length: 0.08462876323398527, volume: 0.1986920420310089, height: 0.6999999999999998}
- {id: 3, label: HEAD_UPARM, length: 0.22533326070019832, volume: 0.21265339113821735,
  height: 0.9552777777777777}
- {id: 4, label: LEG_A, length: 0.2549813361508436, volume: 0.23286060695128225, height: 0.27712264150943394}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
