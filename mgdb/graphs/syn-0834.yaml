id: syn-0834
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_A, length: 0.16757819089194054, volume: 0.11641430765854727,
  height: 0.8745143745143746}
- {id: 1, label: BODY, length: 0.08703137845178036, volume: 0.18718455123985075, height: 0.6067340067340067}
- {id: 2, label: LEG_B, length: 0.2508689175803996, volume: 0.24061882817643185, height: 0.24960127591706538}
- {id: 3, label: HEAD_UPARM, length: 0.24160429111636816, volume: 0.23074391046741274,
  height: 0.8847222222222224}
- {id: 4, label: LEG_A, length: 0.25291722195951133, volume: 0.22503840245775728,
  height: 0.24944567627494452}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
