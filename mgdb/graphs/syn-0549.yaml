id: syn-0549
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1652025550246164, volume: 0.09586079077429983, height: 0.6375438596491227}
- {id: 1, label: LEG_A, length: 0.23972895683657738, volume: 0.25844316309719934,
  height: 0.2585743638375218}
- {id: 2, label: BODY, length: 0.08291622713914905, volume: 0.16402388797364084, height: 0.5976158344579396}
- {id: 3, label: HEAD, length: 0.09036850358351023, volume: 0.11954283360790774, height: 0.8754385964912281}
- {id: 4, label: ARM_A, length: 0.19662020270485228, volume: 0.11841021416803954,
  height: 0.587069525666017}
- {id: 5, label: LEG_A, length: 0.0869918013682479, volume: 0.16577429983525535, height: 0.41475483580746747}
- {id: 6, label: LEG_B, length: 0.13817175334304677, volume: 0.07794481054365733,
  height: 0.17032163742690062}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
