id: syn-1674
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10456612376427053, volume: 0.08630564957042436,
  height: 0.7035537561853352}
- {id: 1, label: LEG_B, length: 0.23843318332020666, volume: 0.22858630564957044,
  height: 0.3943376068376068}
- {id: 2, label: HEAD_UPARM, length: 0.09393350365758327, volume: 0.1517833897422546,
  height: 0.8910256410256411}
- {id: 3, label: LOWBODY, length: 0.07008984048527162, volume: 0.14800833116375944,
  height: 0.6538461538461539}
- {id: 4, label: BODY, length: 0.019576732476139787, volume: 0.023301223639677168,
  height: 0.7617521367521367}
- {id: 5, label: LOWBODY, length: 0.01760347495837147, volume: 0.013538141109086176,
  height: 0.5527065527065527}
- {id: 6, label: ARM_A, length: 0.20874234641415235, volume: 0.15673001822442073,
  height: 0.7164835164835164}
- {id: 7, label: LEG_A, length: 0.24705479492400442, volume: 0.1917469409008071, height: 0.2411858974358974}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
