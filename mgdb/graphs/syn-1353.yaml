id: syn-1353
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14489245476851756, volume: 0.09705350219695011,
  height: 0.6703797468354431}
- {id: 1, label: LEG_B, length: 0.2317609406304603, volume: 0.2342982682863789, height: 0.27910943531735344}
- {id: 2, label: BODY, length: 0.021452501839011043, volume: 0.02132333936417679,
  height: 0.7911392405063291}
- {id: 3, label: HEAD, length: 0.08612573528228604, volume: 0.12173688291548203, height: 0.9050632911392404}
- {id: 4, label: LOWBODY, length: 0.08595573795937489, volume: 0.1916515895580253,
  height: 0.6766877637130803}
- {id: 5, label: LEG_A, length: 0.24876611351143807, volume: 0.24554148358749028,
  height: 0.28542545710267236}
- {id: 6, label: ARM_A, length: 0.18104651600891217, volume: 0.08839493409149651,
  height: 0.7886459532029152}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
