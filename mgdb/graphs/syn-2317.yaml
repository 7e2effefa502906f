id: syn-2317
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18218043797061179, volume: 0.11478510895883777,
  height: 0.7167931688804553}
- {id: 1, label: LEG_B, length: 0.21519014502122064, volume: 0.23441283292978204,
  height: 0.27246732026143794}
- {id: 2, label: BODY, length: 0.08166281112434366, volume: 0.1771337772397094, height: 0.6112132352941175}
- {id: 3, label: HEAD, length: 0.08986980115934051, volume: 0.12832929782082322, height: 0.8741830065359478}
- {id: 4, label: LEG_A, length: 0.2251776481227568, volume: 0.23108353510895882, height: 0.2657563025210084}
- {id: 5, label: ARM_A, length: 0.2059191566017265, volume: 0.1142554479418886, height: 0.820220588235294}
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
