id: syn-0313
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18890381399599662, volume: 0.0961507489128684, height: 0.7971014492753623}
- {id: 1, label: LEG_B, length: 0.23195710504471453, volume: 0.22193589950072473,
  height: 0.2757158006362672}
- {id: 2, label: HEAD, length: 0.08693886944343808, volume: 0.1206313416009019, height: 0.8903985507246378}
- {id: 3, label: BODY, length: 0.08146150331148104, volume: 0.20196488967627632, height: 0.6604554865424431}
- {id: 4, label: LEG_A, length: 0.2430304681160957, volume: 0.257690449347721, height: 0.2706364209199746}
- {id: 5, label: ARM_A, length: 0.1677082400882739, volume: 0.10162667096150749, height: 0.8419822346891069}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
