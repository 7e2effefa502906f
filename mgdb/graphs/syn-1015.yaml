id: syn-1015
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.024485727048531275, volume: 0.0010737294201861132,
  height: 0.5743243243243243}
- {id: 1, label: UNLABELED, length: 0.02396827159071076, volume: 0.000984251968503937,
  height: 0.5743243243243243}
- {id: 2, label: ARM_A, length: 0.19090218719863264, volume: 0.10692555476020042,
  height: 0.7432432432432433}
- {id: 3, label: LEG_B, length: 0.26595215627988417, volume: 0.23514674302075877,
  height: 0.41453615777940106}
- {id: 4, label: BODY_ARM, length: 0.10762797192435072, volume: 0.23049391553328563,
  height: 0.6756756756756757}
- {id: 5, label: HEAD_UPARM, length: 0.10318005204463823, volume: 0.17644953471725125,
  height: 0.891891891891892}
- {id: 6, label: LEG_A, length: 0.2838836339132522, volume: 0.2489262705798139, height: 0.27764127764127755}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
