id: syn-3405
topology: ARM*2+BODY_LEGS+HEAD/c4
provenance:
  kind: synthetic
  unit: mix
  name: rest+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.04758826207660261, volume: 0.0013109283756405673,
  height: 0.61285140562249}
- {id: 1, label: ARM_B, length: 0.1949642578133191, volume: 0.10856870456441425, height: 0.7541594951233506}
- {id: 2, label: UNLABELED, length: 0.034872521997670915, volume: 0.001072577761887737,
  height: 0.6395582329317269}
- {id: 3, label: BODY_LEGS, length: 0.34150234510259503, volume: 0.6585031581456323,
  height: 0.3573706591070163}
- {id: 4, label: HEAD, length: 0.10319659145986354, volume: 0.12149922536050532, height: 0.8909321496512366}
- {id: 5, label: ARM_A, length: 0.19541523747567524, volume: 0.10660231200095341,
  height: 0.7541594951233502}
- {id: 6, label: UNLABELED, length: 0.03487252199767093, volume: 0.0011321654153259445,
  height: 0.6395582329317269}
- {id: 7, label: UNLABELED, length: 0.04758826207660263, volume: 0.0013109283756405673,
  height: 0.61285140562249}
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
