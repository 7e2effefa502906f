id: syn-0373
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.1937099542271629, volume: 0.14482758620689654, height: 0.672531769305963}
- {id: 1, label: LEG_B, length: 0.22021824880494742, volume: 0.19717868338557995,
  height: 0.23106060606060608}
- {id: 2, label: UNLABELED, length: 0.016006113031320962, volume: 0.009717868338557995,
  height: 0.4865319865319866}
- {id: 3, label: BODY, length: 0.07011059977396131, volume: 0.1811912225705329, height: 0.613997113997114}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.2648011905288589, volume: 0.22178683385579936,
  height: 0.8764822134387353}
- {id: 5, label: LEG_A, length: 0.23515389363374858, volume: 0.2452978056426332, height: 0.25372775372775364}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
