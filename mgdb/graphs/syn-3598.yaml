id: syn-3598
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.05035196078302687, volume: 0.03919586034616071,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.17039622082458716, volume: 0.13596621661809313,
  height: 0.6899047619047619}
- {id: 2, label: BODY, length: 0.019949196952844625, volume: 0.012430857074882532,
  height: 0.7533333333333333}
- {id: 3, label: LEG_B, length: 0.22289144962844576, volume: 0.20496044727294357,
  height: 0.2506060606060606}
- {id: 4, label: UNLABELED, length: 0.012654517483898484, volume: 0.008743234401950873,
  height: 0.5133333333333333}
- {id: 5, label: LOWBODY, length: 0.06662179844107724, volume: 0.11485160292630704,
  height: 0.6208333333333332}
- {id: 6, label: HEAD, length: 0.08882066847626052, volume: 0.14262772854338907, height: 0.8726666666666665}
- {id: 7, label: ARM_A, length: 0.15201205293736936, volume: 0.10819009100101112,
  height: 0.6309677419354838}
- {id: 8, label: LEG_A, length: 0.21630213447248997, volume: 0.233033961815262, height: 0.27120567375886534}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
