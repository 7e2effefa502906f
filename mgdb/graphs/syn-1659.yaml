id: syn-1659
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_A, length: 0.17985672588209284, volume: 0.10033670033670034,
  height: 0.7587025316455696}
- {id: 1, label: LEG_B, length: 0.21251215427934253, volume: 0.2461952861952862, height: 0.46279715961716583}
- {id: 2, label: BODY, length: 0.07899199134877904, volume: 0.18909090909090912, height: 0.6716306775874907}
- {id: 3, label: LEG_A, length: 0.26140497091923776, volume: 0.25643097643097645,
  height: 0.2568875651526433}
- {id: 4, label: HEAD_UPARM, length: 0.26723415757054764, volume: 0.20794612794612796,
  height: 0.8913043478260868}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
