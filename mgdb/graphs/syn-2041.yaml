id: syn-2041
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2833779545194527, volume: 0.2734553775743707,
  height: 0.8931962025316454}
- {id: 1, label: LEG_B, length: 0.255415178261949, volume: 0.23579328756674295, height: 0.39417132764203705}
- {id: 2, label: BODY, length: 0.025557901324343688, volume: 0.03861556064073227,
  height: 0.7459915611814346}
- {id: 3, label: LOWBODY, length: 0.07053082524860542, volume: 0.13787185354691076,
  height: 0.6335605322947095}
- {id: 4, label: LEG_A, length: 0.26973260182405756, volume: 0.24075133485888636,
  height: 0.25088607594936707}
- {id: 5, label: ARM_A, length: 0.09538553882159169, volume: 0.07351258581235698,
  height: 0.6981881360138992}
edges:
- [0, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
