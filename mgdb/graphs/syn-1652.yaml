id: syn-1652
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l+hand_on_belly_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.27930615322158936, volume: 0.1951608614730125, height: 0.24149776709034698}
- {id: 1, label: ARM_A, length: 0.23283167866790686, volume: 0.15474607817069927,
  height: 0.6868268434134216}
- {id: 2, label: BODY_ARM, length: 0.10063694176430119, volume: 0.22573783568199948,
  height: 0.6329743164871582}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11040597536096165, volume: 0.1837277319861739,
  height: 0.8732394366197185}
- {id: 4, label: LEG_A, length: 0.27681925098524107, volume: 0.24062749268811487,
  height: 0.28553137003841234}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
