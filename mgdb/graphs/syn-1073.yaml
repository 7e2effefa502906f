id: syn-1073
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.09710330253109482, volume: 0.07960371947510213,
  height: 0.6281094527363184}
- {id: 1, label: LOWBODY, length: 0.06720977490155475, volume: 0.037368558268879824,
  height: 0.7363184079601989}
- {id: 2, label: ARM_B, length: 0.06970227556762705, volume: 0.05970278960632659,
  height: 0.8006396588486141}
- {id: 3, label: BODY, length: 0.02086873208336078, volume: 0.0126010254627618, height: 0.7686567164179104}
- {id: 4, label: LEG_B, length: 0.22548293520833998, volume: 0.22169114452072655,
  height: 0.26738259919912627}
- {id: 5, label: LOWBODY, length: 0.0679398378449188, volume: 0.1304423394455549,
  height: 0.6572139303482586}
- {id: 6, label: HEAD, length: 0.06456651677525517, volume: 0.12157816980968109, height: 0.8945273631840797}
- {id: 7, label: LEG_A, length: 0.21670037468868106, volume: 0.2302076996610759, height: 0.2876687988628286}
- {id: 8, label: ARM_A, length: 0.1704262503991675, volume: 0.1068045537498914, height: 0.8353944562899783}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
