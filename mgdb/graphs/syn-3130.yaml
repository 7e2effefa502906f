id: syn-3130
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+t_pose+rest+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: t_pose
  left_arm_pose: rest
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19197518737016459, volume: 0.10506706408345752,
  height: 0.8436536845054637}
- {id: 1, label: LEG_B, length: 0.2339364936879828, volume: 0.2520119225037258, height: 0.2671819352883231}
- {id: 2, label: BODY, length: 0.07577201803049284, volume: 0.19403874813710878, height: 0.6688978134761268}
- {id: 3, label: HEAD, length: 0.08308485883076841, volume: 0.11520119225037258, height: 0.9023462270133165}
- {id: 4, label: ARM_A, length: 0.16550536526657708, volume: 0.10022354694485842,
  height: 0.7550200803212851}
- {id: 5, label: LEG_A, length: 0.2257632040334901, volume: 0.2318181818181818, height: 0.2556894243641231}
- {id: 6, label: UNLABELED, length: 0.023962872780524242, volume: 0.0016393442622950817,
  height: 0.6457831325301205}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
