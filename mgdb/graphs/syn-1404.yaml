id: syn-1404
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17646534221412224, volume: 0.09374178280305022,
  height: 0.7948028673835125}
- {id: 1, label: LEG_B, length: 0.23819048771498405, volume: 0.2626873520904549, height: 0.19896640826873382}
- {id: 2, label: BODY, length: 0.08500773954184693, volume: 0.19800157770181437, height: 0.5008169934640523}
- {id: 3, label: HEAD, length: 0.08231294187926576, volume: 0.10412831974756773, height: 0.7421875000000001}
- {id: 4, label: LEG_A, length: 0.24155814643565887, volume: 0.24914541151722328,
  height: 0.19896640826873382}
- {id: 5, label: ARM_A, length: 0.17646534221412222, volume: 0.09229555613988957,
  height: 0.7948028673835125}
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
