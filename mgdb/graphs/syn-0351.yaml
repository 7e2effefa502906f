id: syn-0351
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2563025264222359, volume: 0.09375463581071056, height: 0.8213643282136432}
- {id: 1, label: BODY_LEGS, length: 0.45472142295816714, volume: 0.6595460614152202,
  height: 0.3449423419239996}
- {id: 2, label: BODY, length: 0.026093423075366818, volume: 0.018839934727785192,
  height: 0.7686453576864536}
- {id: 3, label: HEAD_UPARM, length: 0.12921391287148448, volume: 0.15160955347871233,
  height: 0.8969748858447488}
- {id: 4, label: ARM_A, length: 0.1336687146727456, volume: 0.07624981456757157, height: 0.7096427612140745}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
