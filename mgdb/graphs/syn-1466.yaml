id: syn-1466
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18336660650754313, volume: 0.09906958458917574,
  height: 0.761100386100386}
- {id: 1, label: LEG_B, length: 0.24884051277916308, volume: 0.22421700956624294,
  height: 0.27634611355541583}
- {id: 2, label: LOWBODY, length: 0.08623719885012074, volume: 0.183331149259599,
  height: 0.6615615615615615}
- {id: 3, label: BODY, length: 0.01947410013581833, volume: 0.018084130520246364,
  height: 0.777027027027027}
- {id: 4, label: HEAD_UPARM, length: 0.08601549764961262, volume: 0.15620495347922944,
  height: 0.8986486486486486}
- {id: 5, label: LEG_A, length: 0.27034217298075225, volume: 0.2366662298519198, height: 0.2608778991757714}
- {id: 6, label: ARM_A, length: 0.10572391109698986, volume: 0.08242694273358668,
  height: 0.722972972972973}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
