id: syn-3255
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17335127590730495, volume: 0.0980231256993659, height: 0.7197823552273611}
- {id: 1, label: LEG_B, length: 0.24772453404195507, volume: 0.24632599776202907,
  height: 0.4128896538535093}
- {id: 2, label: BODY, length: 0.02681072987624343, volume: 0.03148079074972025, height: 0.7710843373493976}
- {id: 3, label: HEAD_UPARM, length: 0.0944403854676174, volume: 0.1679970160387915,
  height: 0.8975903614457832}
- {id: 4, label: ARM_A, length: 0.10307771597951994, volume: 0.08079074972025363,
  height: 0.7209892200380469}
- {id: 5, label: LOWBODY, length: 0.07677493537810158, volume: 0.14837747109287577,
  height: 0.662115127175368}
- {id: 6, label: LEG_A, length: 0.27782042334925766, volume: 0.2270048489369638, height: 0.26189372876119865}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
