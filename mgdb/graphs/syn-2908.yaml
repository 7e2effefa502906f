id: syn-2908
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.19898865868297386, volume: 0.14952775124694898,
  height: 0.6784511784511784}
- {id: 1, label: LEG_B, length: 0.22783802215587795, volume: 0.19972407938023984,
  height: 0.23759186549884218}
- {id: 2, label: UNLABELED, length: 0.013851083531679128, volume: 0.009869468322190385,
  height: 0.505050505050505}
- {id: 3, label: BODY, length: 0.06692642803804286, volume: 0.16671972832431287, height: 0.6176948051948051}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.26908031020967127, volume: 0.22222222222222224,
  height: 0.8711288711288712}
- {id: 5, label: LEG_A, length: 0.223315497381755, volume: 0.25193675050408576, height: 0.2724509533020172}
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
