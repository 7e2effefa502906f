id: syn-2003
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17314809858839675, volume: 0.10409506039477562,
  height: 0.8336917562724013}
- {id: 1, label: LEG_B, length: 0.257490191276671, volume: 0.26092507119709324, height: 0.22614379084967318}
- {id: 2, label: BODY, length: 0.08069879183222745, volume: 0.17853284886575668, height: 0.5840277777777778}
- {id: 3, label: HEAD, length: 0.07511971880162216, volume: 0.11921830501816755, height: 0.7715277777777777}
- {id: 4, label: LEG_A, length: 0.21954629121679933, volume: 0.2377491898261809, height: 0.38762626262626265}
- {id: 5, label: ARM_A, length: 0.19399690828428345, volume: 0.09947952469802614,
  height: 0.7521604938271604}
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
