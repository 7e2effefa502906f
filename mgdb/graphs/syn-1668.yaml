id: syn-1668
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together+hands_on_hips+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.22222803745929215, volume: 0.09336702463676562,
  height: 0.7716165413533834}
- {id: 1, label: BODY, length: 0.1266776764671664, volume: 0.2548325963360707, height: 0.6716791979949875}
- {id: 2, label: BODY_LEGS, length: 0.2927349701977157, volume: 0.38584965255843334,
  height: 0.2462814645308924}
- {id: 3, label: HEAD, length: 0.09076652328048437, volume: 0.09917877447883763, height: 0.9135338345864662}
- {id: 4, label: LEG_A, length: 0.2675927925953413, volume: 0.1667719519898926, height: 0.7270676691729325}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
