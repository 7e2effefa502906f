id: syn-0557
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2237247995027895, volume: 0.10143805309734513, height: 0.8477112676056338}
- {id: 1, label: BODY_LEGS, length: 0.37659599660589405, volume: 0.6704646017699115,
  height: 0.3812365719742181}
- {id: 2, label: HEAD, length: 0.1759544043885269, volume: 0.12964601769911507, height: 0.9353155972874281}
- {id: 3, label: ARM_A, length: 0.2237247995027895, volume: 0.09845132743362832, height: 0.8477112676056338}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
