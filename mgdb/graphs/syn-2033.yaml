id: syn-2033
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+rest
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.02524342205195645, volume: 0.0006630671592308421,
  height: 0.6144444444444443}
- {id: 1, label: ARM_B, length: 0.1800779524071085, volume: 0.10362792459979162, height: 0.7431746031746033}
- {id: 2, label: LEG_B, length: 0.23263425263342594, volume: 0.24003031164156485,
  height: 0.2934472934472933}
- {id: 3, label: BODY, length: 0.026356908810731394, volume: 0.03192194752297055,
  height: 0.759111111111111}
- {id: 4, label: LOWBODY, length: 0.07585691731539417, volume: 0.15705219285781946,
  height: 0.6399999999999998}
- {id: 5, label: HEAD_UPARM, length: 0.0886428884392163, volume: 0.16358814057023777,
  height: 0.8933333333333332}
- {id: 6, label: LEG_A, length: 0.2866366906075237, volume: 0.2317893340911244, height: 0.25711583924349873}
- {id: 7, label: ARM_A, length: 0.08455096773464345, volume: 0.07132708155726059,
  height: 0.7099259259259262}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
