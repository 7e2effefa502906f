id: syn-1645
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2807907140926437, volume: 0.2533333333333333,
  height: 0.8888589640003589}
- {id: 1, label: LEG_B, length: 0.2435206335080398, volume: 0.24145214521452144, height: 0.39333127508490273}
- {id: 2, label: BODY, length: 0.015588845912257447, volume: 0.012673267326732672,
  height: 0.7623066104078762}
- {id: 3, label: LEG_A, length: 0.2642888752635659, volume: 0.24330033003300328, height: 0.250632911392405}
- {id: 4, label: LOWBODY, length: 0.08679142718531911, volume: 0.166996699669967,
  height: 0.6518987341772152}
- {id: 5, label: ARM_A, length: 0.10901950403817409, volume: 0.08224422442244224,
  height: 0.6981012658227849}
edges:
- [0, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
