id: syn-1256
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.16393571089869335, volume: 0.10369159280612684,
  height: 0.6171914042978511}
- {id: 1, label: BODY, length: 0.08255941106300865, volume: 0.19421736511487825, height: 0.6313405797101449}
- {id: 2, label: HEAD_UPARM, length: 0.2641543526210743, volume: 0.23586610446605286,
  height: 0.8881537492123505}
- {id: 3, label: LEG_B, length: 0.25320854190888553, volume: 0.25023664056449535,
  height: 0.2594556380346412}
- {id: 4, label: LEG_A, length: 0.23614198350833812, volume: 0.2159882970484468, height: 0.2732414280664546}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
