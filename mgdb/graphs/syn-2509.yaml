id: syn-2509
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.20293856986445571, volume: 0.11081081081081082,
  height: 0.8604173794047212}
- {id: 1, label: LEG_B, length: 0.23897874135873956, volume: 0.254980694980695, height: 0.27294303797468356}
- {id: 2, label: LOWBODY, length: 0.06725868032016598, volume: 0.14772200772200775,
  height: 0.658227848101266}
- {id: 3, label: BODY, length: 0.012150351070577155, volume: 0.013436293436293437,
  height: 0.7594936708860759}
- {id: 4, label: HEAD_UPARM, length: 0.2669437877009817, volume: 0.23281853281853282,
  height: 0.9033841384655128}
- {id: 5, label: LEG_A, length: 0.21172986968507992, volume: 0.24023166023166023,
  height: 0.46234177215189864}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
