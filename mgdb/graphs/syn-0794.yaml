id: syn-0794
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l+hand_on_belly_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.2068098242820511, volume: 0.10828892164644516, height: 0.7378472222222222}
- {id: 1, label: BODY_ARM, length: 0.10354629752362048, volume: 0.2285973466379408,
  height: 0.6328125}
- {id: 2, label: HEAD_UPARM, length: 0.11483757174200834, volume: 0.17825150243791812,
  height: 0.8749999999999999}
- {id: 3, label: LEG_B, length: 0.2862346233855787, volume: 0.25705862342669233, height: 0.2574013157894736}
- {id: 4, label: LEG_A, length: 0.2885716830667414, volume: 0.2278036058510035, height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
