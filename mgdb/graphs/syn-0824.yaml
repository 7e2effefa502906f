id: syn-0824
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2694759919356834, volume: 0.23657104884261826,
  height: 0.8768115942028986}
- {id: 1, label: BODY, length: 0.07954542068705024, volume: 0.174216413777827, height: 0.6065656565656566}
- {id: 2, label: LEG_B, length: 0.2309566609884026, volume: 0.24587440469597963, height: 0.2494019138755981}
- {id: 3, label: ARM_A, length: 0.1992735785122762, volume: 0.1554989478347547, height: 0.6763731060606062}
- {id: 4, label: LEG_A, length: 0.22074834787658756, volume: 0.18783918484882048,
  height: 0.23717948717948717}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
