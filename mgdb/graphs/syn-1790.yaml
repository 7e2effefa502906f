id: syn-1790
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18144064956448985, volume: 0.10817865429234338,
  height: 0.7367965367965368}
- {id: 1, label: LEG_B, length: 0.26513362723356515, volume: 0.257153905645785, height: 0.26935064935064934}
- {id: 2, label: BODY, length: 0.08115037003238518, volume: 0.17217710750193346, height: 0.6826298701298701}
- {id: 3, label: HEAD, length: 0.08079519458590326, volume: 0.1196829079659706, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.23414227878740299, volume: 0.23472544470224282,
  height: 0.45708639186900063}
- {id: 5, label: ARM_A, length: 0.1573378797962535, volume: 0.10808197989172467, height: 0.7592407592407593}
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
