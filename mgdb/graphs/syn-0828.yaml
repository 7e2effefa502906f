id: syn-0828
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.1823085001862691, volume: 0.1150639244024458, height: 0.8688380281690142}
- {id: 1, label: LEG_B, length: 0.24267518709634597, volume: 0.2432462479155086, height: 0.4665492957746479}
- {id: 2, label: BODY, length: 0.07799827468556929, volume: 0.1614230127848805, height: 0.7042253521126761}
- {id: 3, label: HEAD_UPARM, length: 0.21636323628121548, volume: 0.2226792662590328,
  height: 0.9451846212409593}
- {id: 4, label: LEG_A, length: 0.2806548017506002, volume: 0.2575875486381323, height: 0.27758215962441324}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
