id: syn-3283
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together+hands_on_hips+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.23574567437647784, volume: 0.1053956035822663, height: 0.7579453067257945}
- {id: 1, label: BODY, length: 0.10209669815467058, volume: 0.17615276441418107, height: 0.6775067750677507}
- {id: 2, label: BODY_LEGS, length: 0.28552248282627807, volume: 0.43187032788098584,
  height: 0.2751219512195122}
- {id: 3, label: HEAD, length: 0.1029363729728118, volume: 0.11190881503959738, height: 0.9017216642754663}
- {id: 4, label: ARM_A, length: 0.2736987716697617, volume: 0.17467248908296945, height: 0.7251407129455909}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
