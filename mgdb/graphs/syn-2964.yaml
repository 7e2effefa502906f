id: syn-2964
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16506438493084552, volume: 0.10369212446032454,
  height: 0.7258620689655172}
- {id: 1, label: LEG_B, length: 0.2381011072531023, volume: 0.214455858270061, height: 0.2864341085271318}
- {id: 2, label: BODY, length: 0.10051975198975385, volume: 0.23425636444841444, height: 0.6683333333333333}
- {id: 3, label: UNLABELED, length: 0.014572708006559049, volume: 0.007741551287777281,
  height: 0.8013888888888889}
- {id: 4, label: HEAD, length: 0.07627296502465046, volume: 0.11366681554265297, height: 0.9119444444444446}
- {id: 5, label: LEG_A, length: 0.24795934091317834, volume: 0.2348518683936281, height: 0.24468954248366018}
- {id: 6, label: ARM_A, length: 0.15750974188191058, volume: 0.09133541759714157,
  height: 0.7672839506172839}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
