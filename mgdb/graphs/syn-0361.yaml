id: syn-0361
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l+hand_on_belly_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.22765680536003202, volume: 0.14634910686305233,
  height: 0.6833746898263029}
- {id: 1, label: LEG_B, length: 0.2682547959666755, volume: 0.19711689125665935, height: 0.23461538461538461}
- {id: 2, label: BODY, length: 0.019497551219016362, volume: 0.01096834848010028,
  height: 0.49401709401709404}
- {id: 3, label: BODY_ARM, length: 0.09710549916440568, volume: 0.23252898777812597,
  height: 0.6378205128205128}
- {id: 4, label: HEAD_UPARM, length: 0.10103697219110756, volume: 0.17173299905985584,
  height: 0.8769230769230768}
- {id: 5, label: LEG_A, length: 0.286448376098763, volume: 0.2413036665622062, height: 0.2576312576312575}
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
