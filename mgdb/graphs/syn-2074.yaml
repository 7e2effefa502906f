id: syn-2074
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2808054092693293, volume: 0.26085376930063575, height: 0.24726775956284155}
- {id: 1, label: HEAD_UPARM, length: 0.10622009723612583, volume: 0.15649409627611263,
  height: 0.8682095789135329}
- {id: 2, label: BODY_ARM, length: 0.09157573287074233, volume: 0.2017257039055404,
  height: 0.606193078324226}
- {id: 3, label: LOWARM_A, length: 0.030451026790494377, volume: 0.03424159854677566,
  height: 0.4568306010928962}
- {id: 4, label: ARM_A, length: 0.24124925364805155, volume: 0.15722070844686648,
  height: 0.654909753270409}
- {id: 5, label: LEG_A, length: 0.24969848018525667, volume: 0.189464123524069, height: 0.2243313201035376}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [4, 5]
