id: syn-1837
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18819483325595934, volume: 0.09823410209398824,
  height: 0.8749019607843137}
- {id: 1, label: LEG_B, length: 0.2105609971695266, volume: 0.23969892888159802, height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.07374756237958036, volume: 0.1992666216346618, height: 0.6602777777777776}
- {id: 3, label: HEAD, length: 0.08026467292968777, volume: 0.1227443790408183, height: 0.892549019607843}
- {id: 4, label: LEG_A, length: 0.2594394708280428, volume: 0.24365531216829106, height: 0.25711583924349873}
- {id: 5, label: ARM_A, length: 0.18779246343720307, volume: 0.09640065618064267,
  height: 0.8752941176470587}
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
