id: syn-4429
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2490
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2490
nodes:
- {id: 0, label: ARM_A, length: 0.10753065148169284, volume: 0.08922686945500634,
  height: 0.6465277777777778}
- {id: 1, label: LEG_A, length: 0.22664781400409376, volume: 0.1621039290240811, height: 0.2321875}
- {id: 2, label: HEAD_UPARM, length: 0.08607429742920944, volume: 0.1423320659062104,
  height: 0.9125}
- {id: 3, label: LOWBODY, length: 0.12069484040170858, volume: 0.25906210392902407,
  height: 0.59375}
- {id: 4, label: BODY, length: 0.06361323144736267, volume: 0.10519645120405577, height: 0.7687499999999999}
- {id: 5, label: ARM_B, length: 0.16002044676864083, volume: 0.07401774397972116,
  height: 0.7899999999999998}
- {id: 6, label: LEG_B, length: 0.2354187184672919, volume: 0.16806083650190112, height: 0.22083333333333333}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
