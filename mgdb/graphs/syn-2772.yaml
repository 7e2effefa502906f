id: syn-2772
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r+rest+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
  left_arm_pose: rest
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2563322063717626, volume: 0.21117946542214677,
  height: 0.8957324106113034}
- {id: 1, label: BODY, length: 0.08310122061365292, volume: 0.1918752651675859, height: 0.6653594771241831}
- {id: 2, label: LEG_B, length: 0.23352952453147166, volume: 0.25127280441238864,
  height: 0.3979084967320261}
- {id: 3, label: ARM_A, length: 0.1780648807723246, volume: 0.10002121340687313, height: 0.7275735294117647}
- {id: 4, label: LEG_A, length: 0.24897216771078814, volume: 0.24565125159100548,
  height: 0.26104328523862375}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
