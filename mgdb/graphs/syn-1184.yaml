id: syn-1184
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.16427188897627107, volume: 0.1605175730022731, height: 0.725664511494253}
- {id: 1, label: HEAD, length: 0.070241119358647, volume: 0.12572127994404614, height: 0.8976934523809524}
- {id: 2, label: LEG_B, length: 0.23316410578704563, volume: 0.21647141108585413,
  height: 0.2799161585365853}
- {id: 3, label: BODY, length: 0.017752201983782932, volume: 0.016523867809057527,
  height: 0.7591145833333333}
- {id: 4, label: LOWBODY, length: 0.061186440056995056, volume: 0.12406015037593984,
  height: 0.6555397727272726}
- {id: 5, label: LEG_A, length: 0.23378270013564717, volume: 0.24593460395173977,
  height: 0.307594476744186}
- {id: 6, label: ARM_A, length: 0.16280618499679975, volume: 0.10622486448679837,
  height: 0.8414152298850576}
- {id: 7, label: UNLABELED, length: 0.024269098643389237, volume: 0.0014862738240951213,
  height: 0.8520833333333332}
- {id: 8, label: UNLABELED, length: 0.0325262600614219, volume: 0.0030599755201958377,
  height: 0.848090277777778}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
