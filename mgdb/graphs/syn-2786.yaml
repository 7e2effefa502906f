id: syn-2786
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.16020562146003806, volume: 0.09031768405074271,
  height: 0.8549695740365112}
- {id: 1, label: LEG_B, length: 0.2332500793327825, volume: 0.2514366258267375, height: 0.4324610744273251}
- {id: 2, label: BODY, length: 0.014533484362047244, volume: 0.010842459069717012,
  height: 0.7573435504469989}
- {id: 3, label: HEAD, length: 0.07330859687212196, volume: 0.10885828905995878, height: 0.8563218390804598}
- {id: 4, label: LOWBODY, length: 0.07670658469887832, volume: 0.1817196140084571,
  height: 0.6494252873563219}
- {id: 5, label: ARM_A, length: 0.17494342572953583, volume: 0.09779898080884744,
  height: 0.8048166392993977}
- {id: 6, label: LEG_A, length: 0.26705220754459613, volume: 0.2590263471755394, height: 0.25511458107424273}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
