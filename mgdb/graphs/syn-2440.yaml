id: syn-2440
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.16544247491082162, volume: 0.10266749379652607,
  height: 0.8445721583652619}
- {id: 1, label: LEG_B, length: 0.23842038720730915, volume: 0.2563585607940447, height: 0.23958333333333334}
- {id: 2, label: HEAD, length: 0.07983884445565953, volume: 0.12251861042183623, height: 0.7828703703703703}
- {id: 3, label: BODY, length: 0.07316251733963308, volume: 0.16477977667493796, height: 0.5833333333333334}
- {id: 4, label: UNLABELED, length: 0.01562976346457627, volume: 0.009227667493796526,
  height: 0.6790123456790124}
- {id: 5, label: LEG_A, length: 0.21123518027861501, volume: 0.23767059553349879,
  height: 0.40583333333333327}
- {id: 6, label: ARM_A, length: 0.17393473401457082, volume: 0.10507133995037223,
  height: 0.7538194444444445}
- {id: 7, label: UNLABELED, length: 0.022055659338340538, volume: 0.0007754342431761788,
  height: 0.7955555555555555}
- {id: 8, label: UNLABELED, length: 0.020280438990474017, volume: 0.0009305210918114145,
  height: 0.7799999999999998}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
