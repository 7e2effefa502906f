id: syn-3540
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19853757534885413, volume: 0.09999999999999999,
  height: 0.7772597772597772}
- {id: 1, label: LEG_B, length: 0.1973334929553736, volume: 0.2233990147783251, height: 0.3835978835978836}
- {id: 2, label: BODY, length: 0.01085612698785973, volume: 0.01231527093596059, height: 0.6464646464646465}
- {id: 3, label: HEAD, length: 0.08461648542463804, volume: 0.12450738916256157, height: 0.7474747474747474}
- {id: 4, label: LOWBODY, length: 0.06674245195418754, volume: 0.15554187192118224,
  height: 0.5606060606060606}
- {id: 5, label: LEG_A, length: 0.23915510878078547, volume: 0.2735837438423645, height: 0.22843822843822836}
- {id: 6, label: ARM_A, length: 0.2027587585483016, volume: 0.11065270935960589, height: 0.8221690590111643}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
