id: syn-1111
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1803119665284466, volume: 0.10385835095137422, height: 0.7343283582089551}
- {id: 1, label: BODY, length: 0.07234393172607148, volume: 0.17891120507399577, height: 0.6417910447761194}
- {id: 2, label: UNLABELED, length: 0.0138882453695822, volume: 0.005373502466525723,
  height: 0.7611940298507462}
- {id: 3, label: HEAD, length: 0.0749297111849305, volume: 0.12975687103594083, height: 0.8880597014925372}
- {id: 4, label: LEG_B, length: 0.25233897283521667, volume: 0.2545806906272023, height: 0.2672005824535857}
- {id: 5, label: ARM_A, length: 0.17085614792606793, volume: 0.10606060606060606,
  height: 0.8306902985074626}
- {id: 6, label: LEG_A, length: 0.2353310244296846, volume: 0.22145877378435522, height: 0.28139788860575166}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
