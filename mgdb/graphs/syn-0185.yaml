id: syn-0185
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: legs_together
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.15061055307325874, volume: 0.15722900426533315,
  height: 0.8969748858447488}
- {id: 1, label: BODY_LEGS, length: 0.5596828920948332, volume: 0.7439329313134285,
  height: 0.36537045220209163}
- {id: 2, label: ARM_A, length: 0.289706554831908, volume: 0.09883806442123842, height: 0.8375536183755362}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
