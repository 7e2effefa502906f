id: syn-1473
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.12003431009788663, volume: 0.09487080601619745,
  height: 0.722972972972973}
- {id: 1, label: LEG_B, length: 0.27024151668894997, volume: 0.22020825298881602,
  height: 0.27634611355541583}
- {id: 2, label: BODY, length: 0.08727445238117951, volume: 0.15541843424604704, height: 0.6557271557271556}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.10882616900307787, volume: 0.20966705232034963,
  height: 0.8843843843843843}
- {id: 4, label: LEG_A, length: 0.29358924173101947, volume: 0.23254917084458154,
  height: 0.2608778991757714}
- {id: 5, label: ARM_A, length: 0.1200343100978866, volume: 0.08728628358400822, height: 0.722972972972973}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
