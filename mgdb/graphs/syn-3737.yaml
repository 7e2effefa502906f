id: syn-3737
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.0886349734385226, volume: 0.09659839501736736, height: 0.7228915662650601}
- {id: 1, label: LEG_B, length: 0.22756136919848538, volume: 0.22523655527608097,
  height: 0.39843093303446336}
- {id: 2, label: LOWBODY, length: 0.031085904470035924, volume: 0.037070307821295966,
  height: 0.6024096385542169}
- {id: 3, label: BODY, length: 0.04330344797144567, volume: 0.058030901904419695,
  height: 0.6927710843373495}
- {id: 4, label: UNLABELED, length: 0.011160281534725048, volume: 0.003533357288298,
  height: 0.7590361445783133}
- {id: 5, label: HEAD_UPARM, length: 0.09256731408193097, volume: 0.15840220385674933,
  height: 0.8855421686746987}
- {id: 6, label: UNLABELED, length: 0.009525896143940065, volume: 0.003832794346628339,
  height: 0.5582329317269077}
- {id: 7, label: LOWBODY, length: 0.060240716325956414, volume: 0.0438974727512277,
  height: 0.6154618473895583}
- {id: 8, label: ARM_A, length: 0.2032395580997424, volume: 0.17002036171996648, height: 0.723868446760013}
- {id: 9, label: LEG_A, length: 0.2326805387352157, volume: 0.20337765001796623, height: 0.26048192771084333}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 8]
- [6, 8]
- [6, 9]
- [8, 9]
