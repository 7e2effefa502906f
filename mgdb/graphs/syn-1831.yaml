id: syn-1831
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23205755138628087, volume: 0.098673380458991, height: 0.8557105492589363}
- {id: 1, label: BODY_LEGS, length: 0.41660429266810695, volume: 0.6765759659145928,
  height: 0.3727477477477477}
- {id: 2, label: HEAD, length: 0.1141642754877671, volume: 0.12646460733998258, height: 0.897804054054054}
- {id: 3, label: ARM_A, length: 0.2371738804578451, volume: 0.09828604628643364, height: 0.8561464690496948}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
