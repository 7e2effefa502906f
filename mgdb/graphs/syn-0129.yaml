id: syn-0129
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2504416872126, volume: 0.09449056603773585, height: 0.8459595959595959}
- {id: 1, label: BODY_LEGS, length: 0.40260228729030856, volume: 0.7092830188679246,
  height: 0.31758832565284173}
- {id: 2, label: HEAD, length: 0.09994386970225291, volume: 0.10520754716981132, height: 0.784920634920635}
- {id: 3, label: ARM_A, length: 0.2470121557948385, volume: 0.0910188679245283, height: 0.8411458333333334}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
