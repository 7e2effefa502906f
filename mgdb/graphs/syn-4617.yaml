id: syn-4617
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1185
nodes:
- {id: 0, label: LEG_B, length: 0.2330460419550975, volume: 0.1837572381441032, height: 0.2931385869565217}
- {id: 1, label: BODY_LEGS, length: 0.10507130356354712, volume: 0.28813310855383706,
  height: 0.7779605263157895}
- {id: 2, label: LEG_A, length: 0.18634562383000977, volume: 0.1538517921278311, height: 0.39705882352941174}
- {id: 3, label: BODY, length: 0.02897527873526679, volume: 0.04698380121674118, height: 0.9177083333333332}
- {id: 4, label: ARM_A, length: 0.18122640734449622, volume: 0.12262698819907643,
  height: 0.8357007575757575}
- {id: 5, label: ARM_B, length: 0.19376423195493714, volume: 0.08348603679542622,
  height: 0.8230654761904759}
- {id: 6, label: HEAD, length: 0.07157111261664541, volume: 0.12116103496298465, height: 0.9871527777777778}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
