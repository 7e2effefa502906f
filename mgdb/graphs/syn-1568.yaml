id: syn-1568
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: LEG_B, length: 0.23330444824135774, volume: 0.2354346383543464, height: 0.3893459915611814}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2697541096213752, volume: 0.21446582614465826,
  height: 0.8866033755274263}
- {id: 2, label: BODY, length: 0.08341581415742891, volume: 0.20331785003317848, height: 0.6707619756763464}
- {id: 3, label: LEG_A, length: 0.25663818459909105, volume: 0.25494359654943594,
  height: 0.25071729957805905}
- {id: 4, label: ARM_A, length: 0.15688744338074714, volume: 0.09183808891838088,
  height: 0.6919077757685353}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
