id: syn-0727
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1619371495039014, volume: 0.09177142857142857, height: 0.8419150858175247}
- {id: 1, label: HEAD, length: 0.07340421468731292, volume: 0.12422857142857142, height: 0.774390243902439}
- {id: 2, label: BODY, length: 0.020642008036065182, volume: 0.02034285714285714,
  height: 0.6768292682926829}
- {id: 3, label: LOWBODY, length: 0.06313883764780917, volume: 0.12811428571428574,
  height: 0.597560975609756}
- {id: 4, label: BODY_LEGS, length: 0.29132117349570735, volume: 0.3224, height: 0.2565758010521282}
- {id: 5, label: ARM_A, length: 0.18445730429656942, volume: 0.10297142857142857,
  height: 0.7296167247386759}
- {id: 6, label: LEG_A, length: 0.20509931233263465, volume: 0.2101714285714286, height: 0.4005134788189988}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
