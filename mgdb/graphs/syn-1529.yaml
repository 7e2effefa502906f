id: syn-1529
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.26152351098018584, volume: 0.247913078044256, height: 0.4687304565353346}
- {id: 1, label: BODY_ARM, length: 0.10509629896081756, volume: 0.2259175831456208,
  height: 0.6794871794871795}
- {id: 2, label: HEAD_UPARM, length: 0.11742273482437009, volume: 0.16509871472108123,
  height: 0.8910256410256411}
- {id: 3, label: LEG_A, length: 0.3210408082552071, volume: 0.2590433284748907, height: 0.26018099547511314}
- {id: 4, label: ARM_A, length: 0.19491664697941938, volume: 0.10202729561415133,
  height: 0.7507692307692307}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
