id: syn-1352
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 2
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16681598081802368, volume: 0.08238293304709512,
  height: 0.7241379310344827}
- {id: 1, label: BODY, length: 0.015378868363832633, volume: 0.015430028176573192,
  height: 0.8087201125175809}
- {id: 2, label: HEAD, length: 0.07007965069566899, volume: 0.1039849724942976, height: 0.9113924050632911}
- {id: 3, label: LEG_B, length: 0.2320259104749153, volume: 0.22125318663625385, height: 0.2745253164556962}
- {id: 4, label: LOWBODY, length: 0.09907021455702558, volume: 0.23306051254528376,
  height: 0.6776840131270511}
- {id: 5, label: ARM_A, length: 0.17620896487746365, volume: 0.09781296122366832,
  height: 0.7409827140329385}
- {id: 6, label: LEG_A, length: 0.24042041021307015, volume: 0.24607540587682813,
  height: 0.29614978902953587}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
