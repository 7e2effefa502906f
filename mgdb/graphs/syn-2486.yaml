id: syn-2486
topology: BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.298687330523651, volume: 0.2962962962962963,
  height: 0.9008438818565399}
- {id: 1, label: LEG_B, length: 0.26839669320202364, volume: 0.24603174603174602,
  height: 0.39853325296363273}
- {id: 2, label: BODY, length: 0.03314845981501294, volume: 0.05411942554799698, height: 0.7292545710267228}
- {id: 3, label: LOWBODY, length: 0.056862192590282024, volume: 0.10634920634920635,
  height: 0.6321442270809359}
- {id: 4, label: LEG_A, length: 0.2562863001489486, volume: 0.236432350718065, height: 0.2667205314660202}
- {id: 5, label: LOWARM_A, length: 0.0866190237200819, volume: 0.060770975056689346,
  height: 0.69873417721519}
edges:
- [0, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
