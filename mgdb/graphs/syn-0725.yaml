id: syn-0725
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.02451442246079318, volume: 0.0022714366837024423,
  height: 0.6086956521739132}
- {id: 1, label: UNLABELED, length: 0.0216625002048387, volume: 0.0011357183418512211,
  height: 0.6086956521739132}
- {id: 2, label: ARM_B, length: 0.14219665201035395, volume: 0.08597387847813742,
  height: 0.7710565007351394}
- {id: 3, label: LOWBODY, length: 0.08016216790808965, volume: 0.20340715502555368,
  height: 0.6732229123533471}
- {id: 4, label: LEG_B, length: 0.23551647119400027, volume: 0.211130039750142, height: 0.28272946859903386}
- {id: 5, label: BODY, length: 0.02272160754535049, volume: 0.02271436683702442, height: 0.7922705314009661}
- {id: 6, label: HEAD, length: 0.0694739513043931, volume: 0.11868256672345259, height: 0.9126718691936083}
- {id: 7, label: LEG_A, length: 0.24826923014906618, volume: 0.25212947189097107,
  height: 0.27836822329575944}
- {id: 8, label: ARM_A, length: 0.1554829972231145, volume: 0.10255536626916525, height: 0.8545727136431784}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [3, 8]
- [4, 7]
- [5, 6]
- [5, 8]
