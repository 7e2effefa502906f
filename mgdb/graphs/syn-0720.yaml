id: syn-0720
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23231877082676405, volume: 0.2327538478573801, height: 0.3996702181633689}
- {id: 1, label: BODY, length: 0.08513994184334932, volume: 0.17262761598936993, height: 0.684779299847793}
- {id: 2, label: ARM_B, length: 0.1471649267659441, volume: 0.10962241169305724, height: 0.7221560452650387}
- {id: 3, label: HEAD, length: 0.08784793042483456, volume: 0.13055032665264088, height: 0.8968321917808217}
- {id: 4, label: LEG_A, length: 0.2693705418160579, volume: 0.26353670689846087, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.17815788832305005, volume: 0.0909090909090909, height: 0.825984589041096}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
