id: syn-3473
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.17569965065568346, volume: 0.11597401005271546,
  height: 0.7532197756543414}
- {id: 1, label: LEG_B, length: 0.2353374338899509, volume: 0.22594090964815497, height: 0.45754446356855993}
- {id: 2, label: BODY, length: 0.03187162221303105, volume: 0.033590780924359444,
  height: 0.7523427041499331}
- {id: 3, label: LOWBODY, length: 0.06801085635924584, volume: 0.10402108618364596,
  height: 0.64524765729585}
- {id: 4, label: HEAD_UPARM, length: 0.10280857957776134, volume: 0.172428588942013,
  height: 0.8915662650602408}
- {id: 5, label: LEG_A, length: 0.28521336524900076, volume: 0.26841976216746355,
  height: 0.27247451343836876}
- {id: 6, label: ARM_A, length: 0.10105849205532672, volume: 0.07962486208164767,
  height: 0.7141507205291755}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
