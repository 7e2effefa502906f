id: syn-2898
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.020966640068844446, volume: 0.0009601024109238321,
  height: 0.6081349206349206}
- {id: 1, label: ARM_A, length: 0.15887582744563744, volume: 0.1019842116492426, height: 0.7405045351473925}
- {id: 2, label: LEG_B, length: 0.24502334512257404, volume: 0.2621079581822061, height: 0.271596459096459}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2642200583631541, volume: 0.2157030083208876,
  height: 0.8981227106227108}
- {id: 4, label: BODY, length: 0.07178048331021938, volume: 0.17153829741839133, height: 0.6728670634920635}
- {id: 5, label: LEG_A, length: 0.23913364568957046, volume: 0.24770642201834864,
  height: 0.28579527048914805}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
