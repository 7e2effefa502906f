id: syn-2271
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.19030217376527436, volume: 0.11052227342549922,
  height: 0.7413793103448274}
- {id: 1, label: LEG_B, length: 0.2421465244809138, volume: 0.24208909370199694, height: 0.46773504273504274}
- {id: 2, label: ARM_A, length: 0.041113075718627885, volume: 0.06682027649769585,
  height: 0.7435897435897435}
- {id: 3, label: BODY, length: 0.06412040912382637, volume: 0.09316436251920122, height: 0.6402486402486403}
- {id: 4, label: HEAD_UPARM, length: 0.10071222685404684, volume: 0.17304147465437786,
  height: 0.8910256410256411}
- {id: 5, label: LEG_A, length: 0.2744215931897595, volume: 0.2490783410138249, height: 0.2701400254591743}
- {id: 6, label: LOWARM_A, length: 0.0871839968675513, volume: 0.065284178187404,
  height: 0.7124542124542125}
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
