id: syn-0466
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.025363170668158123, volume: 0.0008665511265164645,
  height: 0.5583333333333332}
- {id: 1, label: ARM_B, length: 0.14913772550018276, volume: 0.07928942807625651,
  height: 0.6829710144927533}
- {id: 2, label: BODY, length: 0.017321391450702623, volume: 0.01613951473136915,
  height: 0.7374999999999999}
- {id: 3, label: HEAD, length: 0.07141577099783437, volume: 0.10842720970537263, height: 0.8368589743589742}
- {id: 4, label: LOWBODY, length: 0.08075905303566604, volume: 0.22162045060658583,
  height: 0.6187499999999999}
- {id: 5, label: LEG_B, length: 0.23910936766925067, volume: 0.22963604852686312,
  height: 0.2506782945736433}
- {id: 6, label: ARM_A, length: 0.1837772457290366, volume: 0.11297660311958406, height: 0.8828869047619045}
- {id: 7, label: LEG_A, length: 0.2331162749491688, volume: 0.23104419410745236, height: 0.23541666666666655}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
