id: syn-3633
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.07725310974069594, volume: 0.08157833834760474,
  height: 0.5902777777777779}
- {id: 1, label: LOWARM_B, length: 0.034761976534639534, volume: 0.03899560286970609,
  height: 0.6333333333333334}
- {id: 2, label: BODY, length: 0.023414095087003046, volume: 0.01880351770423513,
  height: 0.5583333333333333}
- {id: 3, label: LEG_B, length: 0.2554163670990988, volume: 0.26567924091645456, height: 0.2821138211382113}
- {id: 4, label: HEAD_UPARM, length: 0.12055141109897549, volume: 0.19706086554038418,
  height: 0.8416666666666667}
- {id: 5, label: LEG_A, length: 0.2568402124914015, volume: 0.29449201573709793, height: 0.2682539682539682}
- {id: 6, label: ARM_A, length: 0.2317628279481857, volume: 0.10339041888451748, height: 0.8115384615384619}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
