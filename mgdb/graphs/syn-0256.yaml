id: syn-0256
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16450861386979052, volume: 0.0911825233496913, height: 0.7684873949579833}
- {id: 1, label: LEG_B, length: 0.25335130801297046, volume: 0.25265157511476966,
  height: 0.22603254067584475}
- {id: 2, label: BODY, length: 0.0756706274047699, volume: 0.20721861643185055, height: 0.5830882352941177}
- {id: 3, label: HEAD, length: 0.08067627184301726, volume: 0.1095456704131708, height: 0.7816176470588235}
- {id: 4, label: LEG_A, length: 0.25378119909809954, volume: 0.2404622447364255, height: 0.22603254067584475}
- {id: 5, label: ARM_A, length: 0.17201197977135219, volume: 0.09893936995409212,
  height: 0.8321568627450978}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
