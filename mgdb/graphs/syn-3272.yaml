id: syn-3272
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r+hands_on_head+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
  left_arm_pose: hands_on_head
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2155234158667467, volume: 0.22876936829559, height: 0.3933139534883721}
- {id: 1, label: ARM_A, length: 0.16407908142429078, volume: 0.10354588796185936,
  height: 0.6789197299324832}
- {id: 2, label: BODY, length: 0.07429656889411843, volume: 0.18124255065554232, height: 0.6569767441860465}
- {id: 3, label: UNLABELED, length: 0.012813750570966082, volume: 0.004767580452920143,
  height: 0.7674418604651163}
- {id: 4, label: LEG_A, length: 0.2616342416361411, volume: 0.26028009535160906, height: 0.2637812230835486}
- {id: 5, label: HEAD_BODY_ARMS, length: 0.27165294160773695, volume: 0.22139451728247916,
  height: 0.8911001788908766}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
