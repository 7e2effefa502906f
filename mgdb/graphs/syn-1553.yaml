id: syn-1553
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.23116624679338874, volume: 0.1978436657681941, height: 0.24149776709034698}
- {id: 1, label: ARM_B, length: 0.19227039202545584, volume: 0.1570080862533693, height: 0.6868268434134216}
- {id: 2, label: BODY, length: 0.07568048971430887, volume: 0.19285714285714284, height: 0.6267605633802816}
- {id: 3, label: HEAD, length: 0.08555655025446583, volume: 0.1169811320754717, height: 0.8794992175273866}
- {id: 4, label: LEG_A, length: 0.22910797543241868, volume: 0.24622641509433962,
  height: 0.28553137003841234}
- {id: 5, label: ARM_A, length: 0.18621834577996205, volume: 0.08908355795148248,
  height: 0.8115721355157977}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
