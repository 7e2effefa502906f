id: syn-2525
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1972652155404798, volume: 0.1052834257547751, height: 0.8746438746438747}
- {id: 1, label: LEG_B, length: 0.2361539790750916, volume: 0.2540049291435613, height: 0.2764423076923077}
- {id: 2, label: HEAD, length: 0.08937280553976806, volume: 0.12939001848428835, height: 0.8903133903133903}
- {id: 3, label: BODY, length: 0.07661461682792493, volume: 0.15095502156500307, height: 0.6675213675213676}
- {id: 4, label: LOWARM_A, length: 0.023604344950015402, volume: 0.030268022181146024,
  height: 0.5743589743589743}
- {id: 5, label: ARM_A, length: 0.18847039498473242, volume: 0.15596118299445472,
  height: 0.7398676592224979}
- {id: 6, label: LEG_A, length: 0.18851864308198776, volume: 0.1741373998767714, height: 0.4598059598059598}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
