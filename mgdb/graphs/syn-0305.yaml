id: syn-0305
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16397206538406053, volume: 0.08833413346135381,
  height: 0.7313266443701226}
- {id: 1, label: HEAD, length: 0.08135560482209288, volume: 0.1099375900144023, height: 0.8985507246376814}
- {id: 2, label: BODY, length: 0.014438592400220884, volume: 0.01584253480556889,
  height: 0.7826086956521738}
- {id: 3, label: LEG_B, length: 0.25204995704922384, volume: 0.25444071051368217,
  height: 0.26473429951690813}
- {id: 4, label: LOWBODY, length: 0.07252244616766355, volume: 0.18771003360537686,
  height: 0.6739130434782609}
- {id: 5, label: ARM_A, length: 0.1720212003846334, volume: 0.09809569531124981, height: 0.8419822346891069}
- {id: 6, label: LEG_A, length: 0.24364013379210492, volume: 0.24563930228836614,
  height: 0.2898550724637681}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
