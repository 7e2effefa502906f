id: syn-1052
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1928868460010139, volume: 0.16697653829127931, height: 0.725929054054054}
- {id: 1, label: LEG_B, length: 0.2315887613054074, volume: 0.21416555998229306, height: 0.26504914004914004}
- {id: 2, label: LOWBODY, length: 0.01986425517411867, volume: 0.023019034971226204,
  height: 0.5675675675675675}
- {id: 3, label: BODY, length: 0.07557797309571301, volume: 0.13165117308543603, height: 0.6765765765765764}
- {id: 4, label: HEAD, length: 0.08294093255693884, volume: 0.12102700309871622, height: 0.897804054054054}
- {id: 5, label: UNLABELED, length: 0.01074271116167623, volume: 0.004249667994687915,
  height: 0.581081081081081}
- {id: 6, label: ARM_A, length: 0.18659391149916082, volume: 0.16308100929614872,
  height: 0.7319093286835222}
- {id: 7, label: LEG_A, length: 0.1998046092059711, volume: 0.17583001328021247, height: 0.4444444444444446}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
