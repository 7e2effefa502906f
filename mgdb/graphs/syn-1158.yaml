id: syn-1158
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.08316906023532147, volume: 0.021771058315334775,
  height: 0.9377777777777777}
- {id: 1, label: ARM_B, length: 0.09812881458389272, volume: 0.10142548596112311,
  height: 0.8333333333333334}
- {id: 2, label: LOWARM_A, length: 0.08336597370558121, volume: 0.04362850971922247,
  height: 0.9766666666666666}
- {id: 3, label: LEG_B, length: 0.20463945123790703, volume: 0.22755939524838012,
  height: 0.40740740740740744}
- {id: 4, label: BODY, length: 0.06869284535830299, volume: 0.1408207343412527, height: 0.6410256410256411}
- {id: 5, label: HEAD, length: 0.09397240775405916, volume: 0.11092872570194384, height: 0.8592592592592592}
- {id: 6, label: LEG_A, length: 0.22334012039903536, volume: 0.2409503239740821, height: 0.268148148148148}
- {id: 7, label: ARM_A, length: 0.14469132672589993, volume: 0.11291576673866091,
  height: 0.6608695652173914}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
