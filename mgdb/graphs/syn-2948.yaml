id: syn-2948
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2400967940998903, volume: 0.2421903711870636, height: 0.24640843789779945}
- {id: 1, label: ARM_B, length: 0.19514964303370216, volume: 0.11201764057331864,
  height: 0.6625086625086626}
- {id: 2, label: LOWBODY, length: 0.07741200928043554, volume: 0.17412715913267182,
  height: 0.6469017094017094}
- {id: 3, label: HEAD, length: 0.0820087783455595, volume: 0.11708930540242558, height: 0.8971845148315737}
- {id: 4, label: BODY, length: 0.019463492405268314, volume: 0.024549797868430725,
  height: 0.7649572649572649}
- {id: 5, label: LEG_A, length: 0.23133102707837758, volume: 0.24167585446527015,
  height: 0.2744539411206078}
- {id: 6, label: ARM_A, length: 0.15453825575676675, volume: 0.08834987137081955,
  height: 0.7686202686202683}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
