id: syn-3446
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.04802890045373868, volume: 0.003689809974786298,
  height: 0.860759493670886}
- {id: 1, label: ARM_B, length: 0.19338411510174366, volume: 0.10313018879527704,
  height: 0.8599683544303798}
- {id: 2, label: UNLABELED, length: 0.030148220682928165, volume: 0.0013529303240883092,
  height: 0.8658227848101266}
- {id: 3, label: BODY_LEGS, length: 0.3488567476433112, volume: 0.6470081790787774,
  height: 0.35657254138266786}
- {id: 4, label: HEAD, length: 0.11106636864251625, volume: 0.13676895639874545, height: 0.8974017321785477}
- {id: 5, label: ARM_A, length: 0.19735320365246714, volume: 0.10300719512945082,
  height: 0.8595727848101264}
- {id: 6, label: UNLABELED, length: 0.030148220682928172, volume: 0.0013529303240883092,
  height: 0.8658227848101266}
- {id: 7, label: UNLABELED, length: 0.04101422314036679, volume: 0.003689809974786298,
  height: 0.8623417721518986}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
