id: syn-0128
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18109737887448538, volume: 0.11414634146341464,
  height: 0.844857844857845}
- {id: 1, label: LEG_B, length: 0.23849120246612948, volume: 0.24412757973733584,
  height: 0.2683982683982684}
- {id: 2, label: BODY, length: 0.06578379867329878, volume: 0.16652908067542216, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.09503903864547161, volume: 0.12915572232645403, height: 0.894736842105263}
- {id: 4, label: LEG_A, length: 0.23849120246612945, volume: 0.2327954971857411, height: 0.2683982683982684}
- {id: 5, label: ARM_A, length: 0.18109737887448535, volume: 0.11324577861163228,
  height: 0.844857844857845}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
