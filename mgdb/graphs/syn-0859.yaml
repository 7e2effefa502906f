id: syn-0859
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19924612717631393, volume: 0.10388506333418346,
  height: 0.7933118452860595}
- {id: 1, label: LEG_B, length: 0.21367135250606553, volume: 0.23480404658675508,
  height: 0.2876712328767123}
- {id: 2, label: HEAD, length: 0.08701268821060257, volume: 0.11808212190767661, height: 0.8896051571313456}
- {id: 3, label: BODY, length: 0.08340010979019503, volume: 0.22528266598656804, height: 0.6515410958904109}
- {id: 4, label: LEG_A, length: 0.24020751104272772, volume: 0.21202074300773613,
  height: 0.26777560339204176}
- {id: 5, label: ARM_A, length: 0.17646221127409528, volume: 0.10592535917708067,
  height: 0.6859462201927955}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
