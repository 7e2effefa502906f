id: syn-0612
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1887469120481497, volume: 0.13510213143872113, height: 0.9045608108108109}
- {id: 1, label: LEG_B, length: 0.23134896227260113, volume: 0.22069271758436942,
  height: 0.2702702702702703}
- {id: 2, label: BODY, length: 0.07888314211746933, volume: 0.20326376554174067, height: 0.6427364864864864}
- {id: 3, label: HEAD, length: 0.0739463650792237, volume: 0.07770870337477796, height: 0.8639639639639641}
- {id: 4, label: LEG_A, length: 0.23832770643440648, volume: 0.23545737122557725,
  height: 0.2597597597597596}
- {id: 5, label: ARM_A, length: 0.1887469120481497, volume: 0.12777531083481347, height: 0.9045608108108109}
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
