id: syn-1065
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16372804528915527, volume: 0.12266213262084041,
  height: 0.5650584795321637}
- {id: 1, label: LEG_B, length: 0.1581275447488224, volume: 0.08266537122500202, height: 0.1630409356725146}
- {id: 2, label: LEG_A, length: 0.08453865873606181, volume: 0.17213181118937737,
  height: 0.42007797270955166}
- {id: 3, label: LOWBODY, length: 0.04721584227997934, volume: 0.08809003319569265,
  height: 0.5713450292397662}
- {id: 4, label: HEAD_UPARM, length: 0.10755667560939128, volume: 0.15852967371063073,
  height: 0.8508771929824562}
- {id: 5, label: LEG_A, length: 0.24172792671801713, volume: 0.25584972876690143,
  height: 0.24561403508771934}
- {id: 6, label: BODY, length: 0.014046544238161353, volume: 0.018864869241356972,
  height: 0.682261208576998}
- {id: 7, label: ARM_A, length: 0.1830587623804113, volume: 0.10120638005019836, height: 0.7953216374269007}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [6, 7]
