id: syn-2679
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16884208348998742, volume: 0.09635333119452466,
  height: 0.7613095238095238}
- {id: 1, label: LEG_B, length: 0.2519841388802635, volume: 0.26093465939471716, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07550979402642091, volume: 0.1838306063522618, height: 0.6796218487394958}
- {id: 3, label: HEAD, length: 0.07882996288690386, volume: 0.11164581328200195, height: 0.9037114845938377}
- {id: 4, label: LEG_A, length: 0.2519841388802635, volume: 0.25002673510854456, height: 0.27050264550264547}
- {id: 5, label: ARM_A, length: 0.1728498818361609, volume: 0.09720885466794997, height: 0.7624807987711214}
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
