id: syn-3694
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: UNLABELED, length: 0.032077302520213985, volume: 0.003984785364970113,
  height: 0.9235294117647059}
- {id: 1, label: ARM_B, length: 0.10513781540033217, volume: 0.09593672643844714,
  height: 0.8332179930795847}
- {id: 2, label: HEAD_UPARM, length: 0.1897602020298344, volume: 0.1898810601944092,
  height: 0.919934640522876}
- {id: 3, label: LEG_B, length: 0.23910945721901794, volume: 0.245064299945662, height: 0.38832649338805286}
- {id: 4, label: BODY, length: 0.08878562892561002, volume: 0.15661413995049203, height: 0.647289504036909}
- {id: 5, label: ARM_A, length: 0.09731981892214715, volume: 0.07969570729940227,
  height: 0.7038062283737023}
- {id: 6, label: LEG_A, length: 0.24780977498284443, volume: 0.22882328080661715,
  height: 0.2544313725490196}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
