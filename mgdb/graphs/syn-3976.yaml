id: syn-3976
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4200
nodes:
- {id: 0, label: LEG_A, length: 0.24490649858413546, volume: 0.24205708131394724,
  height: 0.25626477541371145}
- {id: 1, label: LEG_B, length: 0.23624071129553467, volume: 0.2552504038772213, height: 0.2745893719806763}
- {id: 2, label: LOWBODY, length: 0.08318560833832529, volume: 0.19964997307485188,
  height: 0.6666666666666666}
- {id: 3, label: ARM_A, length: 0.14340428602625022, volume: 0.07633279483037157,
  height: 0.8411111111111111}
- {id: 4, label: ARM_B, length: 0.18685146888045293, volume: 0.0903338718362951, height: 0.8527777777777779}
- {id: 5, label: BODY, length: 0.016802317444072772, volume: 0.018847603661820138,
  height: 0.7851851851851852}
- {id: 6, label: HEAD, length: 0.08860910943122866, volume: 0.11752827140549273, height: 0.8999999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
