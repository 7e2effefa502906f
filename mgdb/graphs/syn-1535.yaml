id: syn-1535
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LEG_B, length: 0.23190881886567152, volume: 0.23887775551102203,
  height: 0.3455992509363296}
- {id: 1, label: ARM_B, length: 0.167113932045826, volume: 0.09966599866399464, height: 0.6143659711075442}
- {id: 2, label: BODY, length: 0.08452657124494557, volume: 0.20534402137608548, height: 0.595725930821767}
- {id: 3, label: LEG_A, length: 0.2551029725958517, volume: 0.25611222444889775, height: 0.22254681647940075}
- {id: 4, label: HEAD, length: 0.08162728435803207, volume: 0.10781563126252504, height: 0.7914325842696629}
- {id: 5, label: ARM_A, length: 0.17972042088967313, volume: 0.09218436873747493,
  height: 0.8336353751359188}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
