id: syn-2758
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.20484041253678364, volume: 0.10350026925148088,
  height: 0.8907738095238097}
- {id: 1, label: LEG_B, length: 0.2386978992854526, volume: 0.2622509423801831, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.07183600507588038, volume: 0.17835218093699517, height: 0.6792717086834735}
- {id: 3, label: LEG_A, length: 0.2386978992854526, volume: 0.2516962843295638, height: 0.27050264550264547}
- {id: 4, label: HEAD, length: 0.07933361850967961, volume: 0.11373182552504038, height: 0.8981481481481483}
- {id: 5, label: ARM_A, length: 0.16659416530675128, volume: 0.09046849757673667,
  height: 0.7392473118279571}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
