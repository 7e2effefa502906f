id: syn-3270
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.18179557277174893, volume: 0.09793220078407257,
  height: 0.8207626230882045}
- {id: 1, label: LEG_B, length: 0.20731582657278347, volume: 0.2416019678683988, height: 0.45205594876980115}
- {id: 2, label: BODY, length: 0.06790691104873733, volume: 0.1638096702283035, height: 0.6569767441860466}
- {id: 3, label: HEAD, length: 0.06514853111604821, volume: 0.06449381197632409, height: 0.8607235142118863}
- {id: 4, label: ARM_A, length: 0.18489808819945233, volume: 0.1515104927357983, height: 0.9039388225434737}
- {id: 5, label: UNLABELED, length: 0.013308770589611146, volume: 0.004689061419017604,
  height: 0.7661498708010336}
- {id: 6, label: HEAD, length: 0.042247048605714106, volume: 0.018756245676070416,
  height: 0.9254952627045651}
- {id: 7, label: LEG_A, length: 0.23737925109590452, volume: 0.25720654931201475,
  height: 0.2585198186339037}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 7]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
