id: syn-0936
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.0931533045464098, volume: 0.20473118279569893, height: 0.7868852459016393}
- {id: 1, label: LEG_B, length: 0.2439055910773419, volume: 0.237247311827957, height: 0.3062593144560357}
- {id: 2, label: LEG_A, length: 0.25326089611692315, volume: 0.2386236559139785, height: 0.30612972202423366}
- {id: 3, label: ARM_A, length: 0.19647309232683713, volume: 0.12438709677419355,
  height: 0.9355191256830603}
- {id: 4, label: HEAD_UPARM, length: 0.21320711593248798, volume: 0.19501075268817206,
  height: 0.958534233365477}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
