id: syn-3825
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2310
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2310
nodes:
- {id: 0, label: ARM_B, length: 0.12648503135027242, volume: 0.11153796901011653,
  height: 0.6702786377708979}
- {id: 1, label: LEG_B, length: 0.2743398913579773, volume: 0.2329363554872583, height: 0.2604166666666667}
- {id: 2, label: BODY, length: 0.09467721198891613, volume: 0.13971059034447433, height: 0.665296052631579}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.09721503251802147, volume: 0.17953643232168012,
  height: 0.8939628482972135}
- {id: 4, label: LEG_A, length: 0.28243126611053365, volume: 0.22935074913561276,
  height: 0.25402792696025783}
- {id: 5, label: ARM_A, length: 0.12485156667427895, volume: 0.10692790370085799,
  height: 0.6812865497076024}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
