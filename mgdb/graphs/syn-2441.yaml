id: syn-2441
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16947127109515409, volume: 0.11209895632006185,
  height: 0.8395225464190981}
- {id: 1, label: LEG_B, length: 0.21444287407483928, volume: 0.2425976034016235, height: 0.46794871794871784}
- {id: 2, label: BODY, length: 0.07360801439285647, volume: 0.14503285659064552, height: 0.6675213675213676}
- {id: 3, label: HEAD, length: 0.09298174091877934, volume: 0.1361422497100889, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.24569003923154667, volume: 0.25527638190954777,
  height: 0.2764423076923077}
- {id: 5, label: ARM_A, length: 0.20380606028682405, volume: 0.10885195206803247,
  height: 0.8735754985754984}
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
