id: syn-3682
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_A, length: 0.11897369546222862, volume: 0.09547400611620795,
  height: 0.8350762527233114}
- {id: 1, label: UNLABELED, length: 0.03535134904543021, volume: 0.003241590214067278,
  height: 0.9235294117647059}
- {id: 2, label: HEAD_UPARM, length: 0.21302910636674793, volume: 0.2240366972477064,
  height: 0.9156332803391628}
- {id: 3, label: LEG_B, length: 0.2635147352831861, volume: 0.2479510703363914, height: 0.38832649338805286}
- {id: 4, label: BODY_ARM, length: 0.09647012677088965, volume: 0.19810397553516818,
  height: 0.6470588235294118}
- {id: 5, label: LEG_A, length: 0.2726609870715175, volume: 0.23119266055045873, height: 0.2544313725490196}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
