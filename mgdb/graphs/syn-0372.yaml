id: syn-0372
topology: BODY_ARM+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2796395064645986, volume: 0.25977695167286247, height: 0.2359428393911152}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.33923434781119144, volume: 0.2719702602230483,
  height: 0.8715642178910544}
- {id: 2, label: BODY_ARM, length: 0.10333754033646438, volume: 0.2171003717472119,
  height: 0.5862068965517242}
- {id: 3, label: LEG_A, length: 0.2777886053877456, volume: 0.2511524163568773, height: 0.23971566848154865}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [2, 3]
