id: syn-1994
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.18366159393094156, volume: 0.1573995672217518, height: 0.7155425219941349}
- {id: 1, label: BODY, length: 0.07477401710615154, volume: 0.15175463354972246, height: 0.6515151515151514}
- {id: 2, label: LEG_B, length: 0.23123581511540384, volume: 0.21469564399284974,
  height: 0.2612712490761271}
- {id: 3, label: HEAD, length: 0.078043823014137, volume: 0.12061341612569386, height: 0.8854166666666666}
- {id: 4, label: LEG_A, length: 0.24206323835827756, volume: 0.25439834415278956,
  height: 0.2985537190082645}
- {id: 5, label: ARM_A, length: 0.19022151247508845, volume: 0.1011383949571926, height: 0.831285831285831}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
