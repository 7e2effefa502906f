id: syn-3674
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.06266635475482062, volume: 0.039529015979814966,
  height: 0.5702341137123748}
- {id: 1, label: LOWARM_A, length: 0.09661127846562803, volume: 0.0695662621650847,
  height: 0.47567287784679096}
- {id: 2, label: ARM_B, length: 0.05478322169013562, volume: 0.04980175417517721,
  height: 0.6077898550724637}
- {id: 3, label: BODY, length: 0.022191568298057126, volume: 0.016460410909527812,
  height: 0.6005434782608696}
- {id: 4, label: HEAD, length: 0.08082867547547512, volume: 0.1300012014898474, height: 0.7007850241545894}
- {id: 5, label: LEG_B, length: 0.21026946801083934, volume: 0.20455364652168687,
  height: 0.20429841897233203}
- {id: 6, label: LOWBODY, length: 0.06743579581895807, volume: 0.1310825423525171,
  height: 0.5166440217391305}
- {id: 7, label: ARM_A, length: 0.18147230655840818, volume: 0.10074492370539469,
  height: 0.8093535469107551}
- {id: 8, label: UNLABELED, length: 0.012176704961506173, volume: 0.005827225759942328,
  height: 0.42391304347826086}
- {id: 9, label: LEG_A, length: 0.2115646259661716, volume: 0.25243301694100684, height: 0.2257699275362319}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [1, 8]
- [2, 3]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
